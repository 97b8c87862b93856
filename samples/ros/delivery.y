// A delivery robot on ROS 1. It reads its battery level (a std_srvs/Trigger service), then
// serves the orders that arrive on a topic while its shift lasts: for each, it drives to
// the room (a geometry_msgs/Pose2D goal, answered on a reply topic), hands the item over (a
// std_msgs/String it says), and finally drives back to the dock and docks (another service).
// Bumps reported by the robot's bumper (geometry_msgs/Point) are remembered. The robot is
// described entirely by delivery.ros.json (docs/ros.md); mock_robot.py plays the robot.
// From the repository root, without ROS, with a scripted robot:
// `yagi run samples/ros/delivery.y --backend sim:samples/ros/delivery.sim.json`
// With ROS (a master running, ROS_MASTER_URI set, `python3 samples/ros/mock_robot.py`
// started): `yagi run samples/ros/delivery.y --backend ros:samples/ros/delivery.ros.json`
// (tests/ros/ros_e2e_test.sh runs exactly this against a private master).

fluent at[{"dock", "kitchen", "office", "lab"}];
fluent battery[String];
// Orders waiting: item, room.
fluent orders[String][{"kitchen", "office", "lab"}];
fluent delivered[String][{"kitchen", "office", "lab"}];
fluent bumps[String][String];
fluent shift_over;

// Where the rooms are on the map (x, y in metres).
fact place[{"dock", "kitchen", "office", "lab"}][String][String];

action read_battery() external ($level)
effect: battery = {<$level>};
signal: "battery";
end action

// Drives to $room; the robot answers where it arrived.
action goto($room, $x, $y) external ($where)
precondition: not (<$room> in at);
effect: at = {<$where>};
signal: "goto " + $x + " " + $y;
end action

action hand_over($item, $room)
precondition: <$item, $room> in orders and <$room> in at;
effect:
  orders -= <$item, $room>;
  delivered += <$item, $room>;
signal: "say Here is your " + $item;
end action

action dock()
precondition: <"dock"> in at;
signal: "dock";
end action

// Idles a moment, so that events can arrive.
action wait()
signal: "wait";
end action

exogenous-event order($item, $room)
  orders += <$item, $room>;
end exogenous-event

exogenous-event bumped($x, $y)
  bumps += <$x, $y>;
end exogenous-event

exogenous-event end_of_shift()
  shift_over = {<>};
end exogenous-event

proc drive($room)
  if not (<$room> in at) then
    pick <$room, $x, $y> from place such
      goto($room, $x, $y);
    end pick
  end if
end proc

place = {<"dock", "0", "0">, <"kitchen", "4", "1.5">, <"office", "2", "3.5">, <"lab", "-3", "2">};
at = {<"dock">};
read_battery();
// Do not start a shift with less than a fifth of the battery (levels are percentages).
test not (exists <$level> in battery such $level < "20");
while shift_over == {} or exists <_, _> in orders do
  if exists <_, _> in orders then
    pick <$item, $room> from orders such
      drive($room);
      hand_over($item, $room);
    end pick
  else
    wait();
  end if
end while
drive("dock");
dock();
// The shift's report.
delivered;
bumps;

// Actions that make the ROS plug-in fail, one per way a robot can misbehave; run one with
// `yagi run failures.y --proc NAME --backend ros:failures.ros.json` (tests/ros/ros_e2e_test.sh).
// yagi-lint: disable-file unused-action effect-unmentioned-relation -- each action is run on its own with --proc

fluent arrived[String];

action good() external ($where)
effect: arrived += <$where>;
signal: "goto 4 1.5";
end action

action missing_service() external ($v)
effect: arrived += <$v>;
signal: "missing";
end action

action lost_goal() external ($where)
effect: arrived += <$where>;
signal: "goto 99 0";
end action

action missing_key() external ($where)
effect: arrived += <$where>;
signal: "goto 98 0";
end action

action not_json() external ($where)
effect: arrived += <$where>;
signal: "goto 97 0";
end action

action bad_number() external ($where)
effect: arrived += <$where>;
signal: "goto north 0";
end action

action slow_service()
signal: "slow";
end action

action refused()
signal: "refuse";
end action

action unmatched()
signal: "fly";
end action

action unbound() external ($v)
effect: arrived += <$v>;
signal: "say hello";
end action

// /robot/shift_over carries std_msgs/Empty; the mapping expects std_msgs/String there.
action wrong_type() external ($v)
effect: arrived += <$v>;
signal: "wrong type";
end action

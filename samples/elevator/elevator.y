// The classic Golog elevator (Reiter, "Knowledge in Action"), run online without search:
// while some call button is lit, the controller picks a lit floor, drives there, turns the
// button off and cycles the door; then it parks on the ground floor with the door open.
// Calls made while it runs arrive as the exogenous event call_button. From the repository
// root, run it without a robot (the console backend prints the signals on stderr):
// `yagi run samples/elevator/elevator.y`
// or with a scripted robot on which passengers call floor 5 when the door first opens and
// floor 1 when the car goes up to 6:
// `yagi run samples/elevator/elevator.y --backend sim:samples/elevator/elevator.sim.json`

fluent current_floor[{"1", "2", "3", "4", "5", "6"}];

// Floors whose call button is lit.
fluent on[{"1", "2", "3", "4", "5", "6"}];

fluent door_open;

// The elevator only moves with the door closed. Floors are decimal strings, so `<`
// compares them numerically.
action up($n)
precondition: door_open == {} and exists <$c> in current_floor such $c < $n;
effect: current_floor = {<$n>};
signal: "elevator up " + $n;
end action

action down($n)
precondition: door_open == {} and exists <$c> in current_floor such $c > $n;
effect: current_floor = {<$n>};
signal: "elevator down " + $n;
end action

action turnoff($n)
precondition: <$n> in on and current_floor == {<$n>};
effect: on -= <$n>;
signal: "button " + $n + " off";
end action

action open()
precondition: door_open == {};
effect: door_open = {<>};
signal: "door open";
end action

action close()
precondition: door_open == {<>};
effect: door_open = {};
signal: "door close";
end action

// A passenger pressed the call button on floor $n.
exogenous-event call_button($n)
  on += <$n>;
end exogenous-event

proc go_floor($n)
  if exists <$c> in current_floor such $c < $n then
    up($n);
  else
    if exists <$c> in current_floor such $c > $n then
      down($n);
    end if
  end if
end proc

proc serve($n)
  go_floor($n);
  turnoff($n);
  open();
  close();
end proc

proc park()
  go_floor("1");
  open();
end proc

current_floor = {"4"};
on = {<"2">, <"3">, <"6">};

// Serve the lit floors in any order (online, pick chooses at random).
while exists <_> in on do
  pick <$f> from on such
    serve($f);
  end pick
end while
park();

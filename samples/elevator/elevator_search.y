// The classic Golog elevator planned offline: the same domain as elevator.y on four floors,
// but the controller is a nondeterministic program inside `search`. `go_floor` is Reiter's
// `(currentFloor = n)? | up(n) | down(n)` and the floors are served in an order chosen by
// `pick`; breadth-first search finds the plan with the fewest actions, which serves floor 3
// first (the car is already there) and floor 1 last (where it parks), and then executes it.
// It needs no robot: from the repository root, run
// `yagi run samples/elevator/elevator_search.y`
// (the console backend prints the plan's signals on stderr).

fluent current_floor[{"1", "2", "3", "4"}];

// Floors whose call button is lit.
fluent on[{"1", "2", "3", "4"}];

fluent door_open;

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

// Nondeterministic: the planner keeps whichever branch is executable.
proc go_floor($n)
  choose
    test current_floor == {<$n>};
  or
    up($n);
  or
    down($n);
  end choose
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

current_floor = {<"3">};
on = {"1", "3", "4"};

search
  while exists <_> in on do
    pick <$f> from on such
      serve($f);
    end pick
  end while
  park();
end search

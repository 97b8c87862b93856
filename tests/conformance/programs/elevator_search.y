// The elevator planned by `search` (spec 8.5): breadth-first, fewest primitive actions.
// Serving 8 then 10 and serving 10 then 8 both take 10 actions (the car parks on 9); among
// equal plans the first in the fixed order wins, and pick tries candidates in ascending
// value order, where "8" < "10" (numeric), so the plan serves floor 8 first. go_floor is
// Reiter's nondeterministic (currentFloor = n)? | up(n) | down(n).
fluent current_floor[{"1", ..., "10"}];
fluent on[{"1", ..., "10"}];
fluent door_open;

action up($n)
precondition: door_open == {} and exists <$c> in current_floor such $c < $n;
effect: current_floor = {<$n>};
signal: "up " + $n;
end action

action down($n)
precondition: door_open == {} and exists <$c> in current_floor such $c > $n;
effect: current_floor = {<$n>};
signal: "down " + $n;
end action

action turnoff($n)
precondition: <$n> in on and current_floor == {<$n>};
effect: on -= <$n>;
signal: "off " + $n;
end action

action open()
precondition: door_open == {};
effect: door_open = {<>};
signal: "open";
end action

action close()
precondition: door_open == {<>};
effect: door_open = {};
signal: "close";
end action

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

current_floor = {"9"};
on = {"10", "8"};
search
  while exists <_> in on do
    pick <$f> from on such
      serve($f);
    end pick
  end while
  go_floor("9");
  open();
end search

// The Golog elevator run online with --choice first: `pick` takes the first lit floor in
// ascending value order, which is numeric for decimal strings ("2" < "10" < "11"), and the
// preconditions compare floors numerically too. Then the car parks on floor 1.
fluent current_floor[{"1", ..., "12"}];
fluent on[{"1", ..., "12"}];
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

current_floor = {"9"};
on = {"10", "2", "11"};
while exists <_> in on do
  pick <$f> from on such
    serve($f);
  end pick
end while
go_floor("1");
open();

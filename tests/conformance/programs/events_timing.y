// Queued events run after every online transition step (spec 8.6), not only after actions:
// an event due after the second step (the `test`) is seen by the `if` that follows.
fluent seen[String];
fluent flag;
exogenous-event e($x)
  seen += {<$x>};
end exogenous-event
action go()
signal: "go";
end action
go();
test true;
if <"after-test"> in seen then
  flag = {<>};
end if

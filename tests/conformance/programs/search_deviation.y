// A plan is executed online with each precondition checked again (spec 8.5). Events are not
// considered while planning; here the first signal of the plan triggers an event that closes
// the road the plan needs next, so the second action's precondition no longer holds and the
// search fails ("execution deviated from the plan"): exit 1, state after the first action
// and the event.
fluent at[{"a", "b", "c"}];
fluent road[{"a", "b", "c"}][{"a", "b", "c"}];
exogenous-event closed($x, $y)
  road -= {<$x, $y>};
end exogenous-event
action go($to)
precondition: exists <$from> in at such <$from, $to> in road;
effect: at = {<$to>};
signal: "go " + $to;
end action
road = {<"a", "b">, <"b", "c">};
at = {"a"};
search
  go("b");
  go("c");
end search

// A domain error in an action's effect (spec 8.2): the action fails and the state is left
// exactly as before the action, also the part of the effect that came before the bad
// assignment (log does not get "pink"). The failure ends the run (exit 1).
fluent color[{"red", "green"}];
fluent log[String];
fluent wishes[String];

action paint($c)
effect:
  log += {<$c>};
  color = {<$c>};
end action

color = {"red"};
log = {"before"};
wishes = {"green", "pink"};
foreach <$w> in wishes do
  paint($w);
end for
log += {"after"};

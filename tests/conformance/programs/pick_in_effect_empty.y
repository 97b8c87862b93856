// Online, a pick in an effect with no candidate makes the action fail (spec 4), and the
// failure ends the run (exit 1) with the state as before the action.
fluent f[{"a", "b"}];
fluent g[{"a", "b"}];
action take()
effect:
  g = {};
  pick <$x> from f such
    g += {<$x>};
  end pick
end action
g = {"b"};
take();
g = {"a"};

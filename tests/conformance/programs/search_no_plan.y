// A search without a successful execution fails (spec 8.5): nothing of it is executed (no
// signal), the state is unchanged, and the failure ends the run (exit 1).
fluent at[{"a", "b", "c"}];
fact road[{"a", "b", "c"}][{"a", "b", "c"}];
road = {<"a", "b">, <"b", "a">};
at = {"a"};
action go($to)
precondition: exists <$from> in at such <$from, $to> in road;
effect: at = {<$to>};
signal: "go " + $to;
end action
search
  while not (at == {"c"}) do
    pick <$t> from {"a", "b", "c"} such
      go($t);
    end pick
  end while
end search
at = {"b"};

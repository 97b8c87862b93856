// Online pick and choose (spec 8.4). With --choice first, pick takes the first candidate in
// ascending value order ("3" before "7", "10", "25": numeric, not by bytes) and choose its
// first branch; with --choice random the results depend on the seed, and one seed always
// gives the same run (seeds_test.sh).
fact rounds[{"r1", ..., "r6"}];
fact values[{"3", "7", "10", "25"}];
fluent log[String][{"pick", "choose"}][String];
rounds = {<_>};
values = {<_>};
action say($r, $what)
signal: $r + " " + $what;
end action
foreach <$r> in rounds do
  pick <$v> from values such
    log += {<$r, "pick", $v>};
    say($r, $v);
  end pick
  choose
    log += {<$r, "choose", "1">};
  or
    log += {<$r, "choose", "2">};
  or
    log += {<$r, "choose", "3">};
  end choose
end for

// A false test three calls deep (inside if, inside foreach) fails the whole top-level item
// (spec 8.4): nothing after it runs, the run exits 1, and --print-state shows the state after
// the last completed action, including the top-level assignment that ran before.
fluent log[String];
fluent stage[{"0", "1"}];

action note($x)
effect: log += {<$x>};
signal: "note " + $x;
end action

proc deepest($n)
  note("deepest-" + $n);
  test $n != "2";
  note("after-test-" + $n);
end proc

proc middle($n)
  if true then
    deepest($n);
  end if
  note("middle-" + $n);
end proc

proc outer()
  foreach <$n> in {"1", "2", "3"} do
    middle($n);
  end for
  note("outer-end");
end proc

stage = {"0"};
outer();
stage = {"1"};
note("top-after");

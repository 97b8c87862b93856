// `_` in a set literal on the right of a fluent assignment expands to the assigned
// relation's column domains (spec 7); several `_` give the cartesian product; in a pattern
// `_` is "don't care".
fluent todo[{"t1", "t2", "t3"}];
fluent at[{"r1", "r2"}][{"A", "B", "C"}];
fluent grid[{"x1", ..., "x3"}][{"y1", "y2"}];
fluent cube[{"a", "b"}][{"a", "b"}][{"0", "1"}];
fluent xs[String];
todo += {<_>};
todo -= {"t2"};
at = {<"r1", _>};
at += {<"r2", "B">};
at -= {<_, "B">};
at += {<"r2", "C">};
grid = {<_, _>};
grid -= {<"x2", _>};
cube = {<_, _, "1">} + {<"a", "a", _>};
foreach <$x, _> in grid do
  xs += {<$x>};
end for
if <_, "y2"> in grid and not (<"x2", _> in grid) then
  xs += {"pattern-ok"};
end if

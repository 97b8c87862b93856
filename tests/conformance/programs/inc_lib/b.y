// Included by inc_lib/a.y, inc_lib/sub/c.y and includes.y: loaded once.
fluent chain[String][String];
fluent last[String];
action note($x)
effect:
  foreach <$p> in last do
    chain += {<$p, $x>};
  end for
  last = {<$x>};
end action
last = {"start"};
note("b");

// Exogenous events from a sim scenario (spec 8.6): by name (keys in any order, a key
// without `$` gets one), by position, and triggered by a signal with a capture group. An
// unknown event and one with the wrong number of values are reported and dropped; events
// of one poll run first come, first served (mark "second" runs last). The loop waits for
// `finish`, which the first `wait` signal triggers.
fluent got[String][String];
fluent last[String];
fluent done;

exogenous-event pair($a, $b)
  got += {<$a, $b>};
end exogenous-event

exogenous-event mark($v)
  last = {<$v>};
end exogenous-event

exogenous-event finish()
  done = {<>};
end exogenous-event

action ping($x)
signal: "ping " + $x;
end action

action wait()
signal: "wait";
end action

ping("7");
while done == {} do
  wait();
end while

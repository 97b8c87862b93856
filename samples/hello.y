// Hello, YAGI: the smallest useful program. It declares a fluent, an action that greets
// someone by sending a signal to the robot and remembers whom it greeted, calls it, checks
// the result and prints the fluent. It needs no robot: from the repository root, run
// `yagi run samples/hello.y`
// (the console backend prints the signal on stderr; add `--trace FILE.jsonl` to record it).

// Everyone greeted so far.
fluent greeted[String];

// Greets $who, once.
action greet($who)
precondition: not (<$who> in greeted);
effect: greeted += <$who>;
signal: "say Hello, " + $who + "!";
end action

greet("world");
test <"world"> in greeted;
greeted;

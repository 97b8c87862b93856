// Setting actions through the console backend (spec 4, 8.4; docs/system-interface.md): one
// stdin line per external variable, in declaration order; the whole line is the value
// (blanks included, an empty line is the empty string). The effect and a later decision
// use the answers.
fluent answers[String][String][String];
fluent mood[{"good", "bad"}];

action ask($q) external ($a, $b)
effect: answers += {<$q, $a, $b>};
signal: "ask " + $q;
end action

action feel() external ($m)
effect:
  if $m == "fine" then
    mood = {"good"};
  else
    mood = {"bad"};
  end if
signal: "how are you?";
end action

ask("one");
ask("two");
feel();

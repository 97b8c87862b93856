// Highlight test: statements, block closers, calls, variables and their scopes.
fluent at[String][String];
fluent todo[String];
action goto($to)
signal: "goto " + $to;
end action

$g = "global";
// <- variable
// ^ operator
//   ^ string
//           ^ punctuation.delimiter
proc run($item, $g)
//              ^ variable.parameter
  if <$item, _> in at then
//^ keyword.conditional
//   ^ punctuation.bracket
//    ^ variable.parameter
//           ^ variable.builtin
//            ^ punctuation.bracket
//              ^ keyword.operator
//                 ^ property
//                    ^ keyword.conditional
    goto($g);
//  ^ function.call
//      ^ punctuation.bracket
//       ^ variable.parameter
//         ^ punctuation.bracket
  else
//^ keyword.conditional
    test false;
//  ^ keyword
//       ^ constant.builtin
  end if
//^ keyword.conditional
//    ^ keyword.conditional
  while not (todo == {}) do
//^ keyword.repeat
//      ^ keyword.operator
//           ^ property
//                ^ operator
//                       ^ keyword.repeat
    todo;
//  ^ property
//      ^ punctuation.delimiter
  end while
//^ keyword.repeat
//    ^ keyword.repeat
  foreach <$a, $b> in at - {<"M1", "M2">} do
//^ keyword.repeat
//         ^ variable
//                 ^ keyword.operator
//                    ^ property
//                       ^ operator
//                                        ^ keyword.repeat
    goto($a + "/" + $b);
//       ^ variable
//          ^ operator
//                  ^ variable
  end for
//^ keyword.repeat
//    ^ keyword.repeat
  pick <$p> from todo + {"A", "B"} such
//^ keyword
//      ^ variable
//          ^ keyword
//               ^ property
//                    ^ operator
//                       ^ string
//                                 ^ keyword
    $x = $p;
//  ^ variable
//       ^ variable
    goto($x);
//       ^ variable
  end pick
//^ keyword
//    ^ keyword
  choose goto("M1"); or goto("M2"); or todo -= {"A"}; end choose
//^ keyword
//                   ^ keyword
//                                  ^ keyword
//                                          ^ operator
//                                                    ^ keyword
//                                                        ^ keyword
  search
//^ keyword
    todo += {<*>};
//            ^ constant.builtin
//       ^ operator
  end search
//^ keyword
//    ^ keyword
  ;
//^ punctuation.delimiter
end proc

proc plain()
  goto($g);
//     ^ variable
end proc

run("box", "M1");
// <- function.call
//  ^ string
//       ^ punctuation.delimiter

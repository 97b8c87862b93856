// Highlight test: formulas, quantifiers, comparisons, tuples versus comparison operators.
fluent at[String][String];
fluent seen[String];
fact road[String][String];

proc check($from)
  test exists <$to> in road such <$from, $to> in road and not (<$to> in seen);
//^ keyword
//     ^ keyword.operator
//            ^ punctuation.bracket
//             ^ variable
//                  ^ keyword.operator
//                     ^ property
//                          ^ keyword
//                                ^ variable.parameter
//                                       ^ variable
//                                                    ^ keyword.operator
//                                                        ^ keyword.operator
//                                                            ^ punctuation.bracket
  test all <$x, _> in at such $x != "robot" implies false;
//     ^ keyword.operator
//          ^ variable
//              ^ variable.builtin
//                       ^ keyword
//                            ^ variable
//                               ^ operator
//                                          ^ keyword.operator
//                                                  ^ constant.builtin
  test true or $from == "home";
//     ^ constant.builtin
//          ^ keyword.operator
//             ^ variable.parameter
//                   ^ operator
//                      ^ string
  test $from < "10" and $from <= "9" and $from > "0" and $from >= "-1";
//     ^ variable.parameter
//           ^ operator
//             ^ string
//                            ^ operator
//                                             ^ operator
//                                                             ^ operator
  test seen < seen + {"a"} or seen >= <"b"> - seen;
//     ^ property
//          ^ operator
//                 ^ operator
//                   ^ punctuation.bracket
//                                 ^ operator
//                                    ^ punctuation.bracket
//                                        ^ punctuation.bracket
//                                          ^ operator
  test ((exists <$from, $y> in road such $from != $y) and $from == "x");
//       ^ keyword.operator
//               ^ variable
//                      ^ variable
//                                       ^ variable
//                                                ^ variable
//                                                        ^ variable.parameter
end proc

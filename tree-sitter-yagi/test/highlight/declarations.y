// Highlight test: declarations, sections, closers, relation names, domains.
@include "lib/common.y";
// <- keyword.import
//       ^ string.special.path
//                     ^ punctuation.delimiter

// The positions of things.
// <- comment
fluent at[{"robot", "box"}][{"M1", ..., "M24", "R1"}];
// <- keyword.type
//     ^ property
//       ^ punctuation.bracket
//        ^ punctuation.bracket
//         ^ string
//                ^ punctuation.delimiter
//                                 ^ operator
//                       ^ punctuation.bracket
//                        ^ punctuation.bracket
//                                                   ^ punctuation.delimiter
fact connected[String][String];
// <- keyword.type
//   ^ property
//             ^ type.builtin
//                     ^ type.builtin
fluent door_open;
//     ^ property
fluent lamp[String];

/* A block comment
   over two lines. */
//                 ^ comment
action goto($to) external ($ok)
// <- keyword
//     ^ function
//         ^ punctuation.bracket
//          ^ variable.parameter
//             ^ punctuation.bracket
//               ^ keyword.modifier
//                         ^ variable.parameter
precondition: not (<"robot", $to> in at);
// <- keyword
//          ^ punctuation.delimiter
//            ^ keyword.operator
//                 ^ punctuation.bracket
//                  ^ string
//                           ^ variable.parameter
//                              ^ punctuation.bracket
//                                ^ keyword.operator
//                                   ^ property
effect:
// <- keyword
//    ^ punctuation.delimiter
  at -= {<"robot", _>};
//^ property
//   ^ operator
//      ^ punctuation.bracket
//                 ^ variable.builtin
  at += <"robot", $to>;
//   ^ operator
//                ^ variable.parameter
  lamp = {$ok};
//^ property
//     ^ operator
//        ^ variable.parameter
signal: "goto " + $to;
// <- keyword
//      ^ string
//              ^ operator
//                ^ variable.parameter
end action
// <- keyword
//  ^ keyword

proc deliver($item, $place)
// <- keyword
//   ^ function
//           ^ variable.parameter
//                  ^ variable.parameter
  goto($place);
//^ function.call
//     ^ variable.parameter
end proc
// <- keyword
//  ^ keyword

exogenous-event light($r)
// <- keyword
//              ^ function
//                    ^ variable.parameter
  lamp += {$r};
//         ^ variable.parameter
end exogenous-event
// <- keyword
//  ^ keyword

sense probe($a) external ($b)
// <- keyword
//    ^ function
//          ^ variable.parameter
//              ^ keyword.modifier
//                        ^ variable.parameter
  <$a, $b> in at
// ^ variable.parameter
//     ^ variable.parameter
//         ^ keyword.operator
end sense
// <- keyword
//  ^ keyword

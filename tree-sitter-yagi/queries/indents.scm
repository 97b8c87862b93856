; Indentation for YAGI.
;
; EDITOR CONVENTION, not core tree-sitter: these captures follow nvim-treesitter's indent
; query (@indent.begin, @indent.end, @indent.branch, @indent.ignore, @indent.auto and the
; indent.immediate property; @indent.dedent is not needed: no YAGI construct dedents its
; children). Helix and Zed use similar but not identical names.
;
; The layout is the formatter's: one level per block; closers (`end if`, `end proc`, ...)
; and `else` / `or` at the level of their construct; an action's section labels
; (`precondition:`, `effect:`, `signal:`) and `end action` at the level of `action`, with the
; effect block one level in:
;
;   action goto($to)
;   precondition: <$to> in place;
;   effect:
;     at = {<$to>};
;   signal: "goto " + $to;
;   end action

; ---------------------------------------------------------------------------- blocks

; constructs whose body is indented (an action is not: its sections are)
[
  (procedure_declaration)
  (exogenous_event_declaration)
  (sense_declaration)
  (if_statement)
  (while_statement)
  (foreach_statement)
  (pick_statement)
  (choose_statement)
  (search_statement)
] @indent.begin

; the effect block; `effect: a();` on one line still opens the block for the next line
((effect_section) @indent.begin
  (#set! indent.immediate 1))

; a relation whose domains continue on the next lines
[
  (fluent_declaration)
  (fact_declaration)
] @indent.begin

; a precondition or signal continued over several lines
[
  (precondition_section)
  (signal_section)
] @indent.begin

; `;` ends these: the next line goes back to the level of the declaration or section label
[
  (fluent_declaration
    ";" @indent.end)
  (fact_declaration
    ";" @indent.end)
  (precondition_section
    ";" @indent.end)
  (signal_section
    ";" @indent.end)
]

; ---------------------------------------------------------------------------- closers

; `end` stands at the level of its construct (not for `end action`: an action does not
; indent, see above)
[
  (procedure_declaration
    "end" @indent.branch)
  (exogenous_event_declaration
    "end" @indent.branch)
  (sense_declaration
    "end" @indent.branch)
  (if_statement
    "end" @indent.branch)
  (while_statement
    "end" @indent.branch)
  (foreach_statement
    "end" @indent.branch)
  (pick_statement
    "end" @indent.branch)
  (choose_statement
    "end" @indent.branch)
  (search_statement
    "end" @indent.branch)
]

; the keyword after `end` is the last token of the construct: the line after it is not
; inside the construct any more
[
  (action_declaration
    "action" @indent.end .)
  (procedure_declaration
    "proc" @indent.end .)
  (exogenous_event_declaration
    "exogenous-event" @indent.end .)
  (sense_declaration
    "sense" @indent.end .)
  (if_statement
    "if" @indent.end .)
  (while_statement
    "while" @indent.end .)
  (foreach_statement
    "for" @indent.end .)
  (pick_statement
    "pick" @indent.end .)
  (choose_statement
    "choose" @indent.end .)
  (search_statement
    "search" @indent.end .)
]

; ---------------------------------------------------------------------------- branches

(if_statement
  "else" @indent.branch)

(choose_statement
  "or" @indent.branch)

; ---------------------------------------------------------------------------- brackets

[
  (parameter_list)
  (argument_list)
  (set_literal)
  (finite_domain)
  (domain)
  (tuple)
  (parenthesized_formula)
] @indent.begin

; a closing bracket at the start of a line stands at the level of the line that opened it.
; (Not @indent.end: a line ending in `)` is usually a header, `proc p($x)`, whose body
; follows.)
[
  ")"
  "]"
  "}"
] @indent.branch

(tuple
  ">" @indent.branch)

; ---------------------------------------------------------------------------- while typing

; An unfinished construct (no closer yet) is an ERROR node; indent the line after a header
; keyword anyway.
(ERROR
  [
    "then"
    "else"
    "do"
    "such"
    "choose"
    "search"
  ] @indent.begin
  (#set! indent.immediate 1))

(ERROR
  [
    "proc"
    "exogenous-event"
  ]
  .
  (identifier)
  .
  (parameter_list) @indent.begin
  (#set! indent.immediate 1))

(ERROR
  [
    "precondition"
    "effect"
    "signal"
  ]
  .
  ":" @indent.begin
  (#set! indent.immediate 1))

(ERROR
  [
    "("
    "["
    "{"
  ] @indent.begin
  (#set! indent.immediate 1))

; ---------------------------------------------------------------------------- verbatim text

; a string's newlines are part of its value: never re-indent inside it
(string) @indent.ignore

; keep a block comment's own layout
(comment) @indent.auto

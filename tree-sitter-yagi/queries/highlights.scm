; Syntax highlighting for YAGI (language specification, sections 1-7).
;
; Capture names follow the common tree-sitter / nvim-treesitter vocabulary. A theme that does
; not know a sub-scope such as @keyword.conditional falls back to its prefix (@keyword).
;
; Conventions:
;   callables (actions, procedures, sense declarations) and exogenous events: @function;
;     calls: @function.call
;   relations (fluents and facts), at the declaration and at every use: @property
;   `$x` variables: @variable; parameters and external variables: @variable.parameter
;     (with locals.scm, references to a parameter inherit @variable.parameter)
;   `_` wildcard: @variable.builtin; `*` unknown: @constant.builtin; true/false: @constant.builtin
;   `String`: @type.builtin; `...` (range shorthand in a domain): @operator
;   section labels `precondition:` `effect:` `signal:` are reserved words: @keyword
;   `end` takes the group of the construct it closes, like the closer keyword after it
;   sub-scopes used: @keyword.import .type .modifier .conditional .repeat .operator,
;     @string.special.path, @function.call; all fall back to a name of the standard list
;
; Precedence: when several patterns match the same node, the LAST one wins (tree-sitter
; highlight >= 0.22, the CLI's `highlight`/`test`, and Neovim). General patterns therefore come
; first and specific ones after them. An editor with first-match-wins semantics must reverse
; the order inside each section.

; ---------------------------------------------------------------------------- punctuation

[
  ";"
  ","
  ":"
] @punctuation.delimiter

[
  "("
  ")"
  "["
  "]"
  "{"
  "}"
] @punctuation.bracket

; `<` `>` around a tuple are brackets; as comparison operators see below
(tuple
  [
    "<"
    ">"
  ] @punctuation.bracket)

; ---------------------------------------------------------------------------- operators

[
  "="
  "+="
  "-="
  "+"
  "-"
] @operator

(comparison
  operator: _ @operator)

(ellipsis) @operator

; ---------------------------------------------------------------------------- keywords

"@include" @keyword.import

[
  "fluent"
  "fact"
] @keyword.type

; declaration keywords: plain @keyword, not @keyword.function, which themes that match
; capture names by their parts (tree-sitter-highlight, the CLI) resolve to @function
[
  "action"
  "proc"
  "exogenous-event"
  "sense"
] @keyword

"external" @keyword.modifier

; section labels
[
  "precondition"
  "effect"
  "signal"
] @keyword

[
  "test"
  "pick"
  "from"
  "such"
  "choose"
  "search"
  "end"
] @keyword

[
  "if"
  "then"
  "else"
] @keyword.conditional

[
  "while"
  "do"
  "foreach"
  "for"
] @keyword.repeat

[
  "not"
  "and"
  "or"
  "implies"
  "in"
  "exists"
  "all"
] @keyword.operator

; `or` between the branches of `choose` is not the connective
(choose_statement
  "or" @keyword)

; `end` of a closer takes the group of the keyword that follows it (@keyword, above, for
; declarations, pick, choose and search)
(if_statement
  "end" @keyword.conditional)

[
  (while_statement
    "end" @keyword.repeat)
  (foreach_statement
    "end" @keyword.repeat)
]

; ---------------------------------------------------------------------------- literals

(string) @string

(include_directive
  path: (string) @string.special.path)

(boolean) @constant.builtin

(string_domain) @type.builtin

; ---------------------------------------------------------------------------- variables

(variable) @variable

(parameter_list
  parameter: (variable) @variable.parameter)

(wildcard) @variable.builtin

(unknown) @constant.builtin

; ---------------------------------------------------------------------------- names

[
  (action_declaration
    name: (identifier) @function)
  (procedure_declaration
    name: (identifier) @function)
  (sense_declaration
    name: (identifier) @function)
  (exogenous_event_declaration
    name: (identifier) @function)
]

(call_statement
  name: (identifier) @function.call)

[
  (fluent_declaration
    name: (identifier) @property)
  (fact_declaration
    name: (identifier) @property)
  (relation_reference
    name: (identifier) @property)
  (fluent_assignment
    name: (identifier) @property)
  (fluent_query
    name: (identifier) @property)
]

; ---------------------------------------------------------------------------- comments

(comment) @comment

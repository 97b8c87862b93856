; Tags for code navigation (`tree-sitter tags`, GitHub search-based navigation, editor symbol
; pickers).
;
; Kinds:
;   actions, procedures          @definition.function  (one namespace: the callables)
;   sense declarations           @definition.function  (legacy callables; parsed, then reported)
;   exogenous events             @definition.interface (their own namespace; triggered by the
;                                system interface, never called from YAGI code, so they must
;                                not be candidates for a call of the same name)
;   fluents, facts (relations)   @definition.constant
;   calls                        @reference.call
;
; The doc comment of a declaration is the run of `//` lines directly above it with no blank
; line between (specification, section 1). `#select-adjacent!` keeps only the comments
; adjacent to the declaration; `#strip!` removes the `//` marker (and one blank after it) and
; blanks out a `/* ... */` comment, which is never a doc comment (the grammar has a single
; `comment` node, so a block comment directly above a declaration can only be emptied, not
; excluded: it leaves an empty first line, or an empty doc).

(
  (comment)* @doc
  .
  [
    (action_declaration
      name: (identifier) @name)
    (procedure_declaration
      name: (identifier) @name)
    (sense_declaration
      name: (identifier) @name)
  ] @definition.function
  (#strip! @doc "(?s)^//[ \t]?|^/\\*.*")
  (#select-adjacent! @doc @definition.function)
)

(
  (comment)* @doc
  .
  (exogenous_event_declaration
    name: (identifier) @name) @definition.interface
  (#strip! @doc "(?s)^//[ \t]?|^/\\*.*")
  (#select-adjacent! @doc @definition.interface)
)

(
  (comment)* @doc
  .
  [
    (fluent_declaration
      name: (identifier) @name)
    (fact_declaration
      name: (identifier) @name)
  ] @definition.constant
  (#strip! @doc "(?s)^//[ \t]?|^/\\*.*")
  (#select-adjacent! @doc @definition.constant)
)

(call_statement
  name: (identifier) @name) @reference.call

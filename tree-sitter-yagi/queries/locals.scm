; Local scopes, definitions and references for YAGI `$variables` (specification 8.3).
;
; Scope is lexical. A frame is opened by each action, procedure, exogenous event (and the
; legacy sense declaration); it holds the parameters, the external variables and the
; variables assigned in the body. The binders `exists`/`all`, `pick` and `foreach` bind their
; pattern's variables for their body only. Top-level `$x = ...;` creates globals in the file's
; root scope, which every declaration sees (scopes inherit, the tree-sitter default).
;
; Approximation: a pattern variable that is already bound (a parameter used as a constant in
; `pick <$p, $q> from ...`) is matching, not binding; a query cannot tell the two apart, so
; every pattern variable of a binder is marked as a definition, as the specification's binders
; would define it. Tools that need the exact rule use the language server's resolver.

; ---------------------------------------------------------------------------- scopes

[
  (action_declaration)
  (procedure_declaration)
  (exogenous_event_declaration)
  (sense_declaration)
  (quantified_formula)
  (pick_statement)
  (foreach_statement)
] @local.scope

; ---------------------------------------------------------------------------- definitions

; parameters and external variables: `action a($p) external ($e)`
(parameter_list
  parameter: (variable) @local.definition)

; `$x = value;` binds `$x` in the current frame (a global at top level)
(variable_assignment
  variable: (variable) @local.definition)

; pattern variables of the binders
(quantified_formula
  pattern: (tuple
    element: (variable) @local.definition))

(pick_statement
  pattern: (tuple
    element: (variable) @local.definition))

(foreach_statement
  pattern: (tuple
    element: (variable) @local.definition))

; ---------------------------------------------------------------------------- references

(variable) @local.reference

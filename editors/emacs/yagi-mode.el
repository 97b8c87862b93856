;;; yagi-mode.el --- YAGI programs  -*- lexical-binding: t; -*-

(defvar yagi-mode-syntax-table
  (let ((st (make-syntax-table)))
    (modify-syntax-entry ?/ ". 124b" st)   ; // and /* */ comments
    (modify-syntax-entry ?* ". 23" st)
    (modify-syntax-entry ?\n "> b" st)
    (modify-syntax-entry ?\\ "." st)       ; YAGI strings have no escapes
    (modify-syntax-entry ?_ "_" st)
    (modify-syntax-entry ?$ "'" st)
    (modify-syntax-entry ?< "." st)
    (modify-syntax-entry ?> "." st)
    st))

(defconst yagi-font-lock-keywords
  (let ((id "[A-Za-z][A-Za-z0-9_]*"))
    `((,(concat "\\_<\\(action\\|proc\\|exogenous-event\\|sense\\)\\s-+\\(" id "\\)")
       (1 font-lock-keyword-face) (2 font-lock-function-name-face))
      (,(concat "\\_<\\(fluent\\|fact\\)\\s-+\\(" id "\\)")
       (1 font-lock-keyword-face) (2 font-lock-variable-name-face))
      ("@include\\_>" . font-lock-preprocessor-face)
      (,(regexp-opt '("fluent" "fact" "action" "proc" "exogenous-event" "sense" "external"
                      "precondition" "effect" "signal" "end" "if" "then" "else" "while" "do"
                      "foreach" "for" "in" "pick" "from" "such" "choose" "or" "search" "test"
                      "not" "exists" "all" "implies" "and")
                    'symbols)
       . font-lock-keyword-face)
      (,(regexp-opt '("true" "false") 'symbols) . font-lock-constant-face)
      ("\\_<String\\_>" . font-lock-type-face)
      (,(concat "\\$" id) . font-lock-variable-name-face)
      (,(concat "\\(" id "\\)\\s-*(") 1 font-lock-function-call-face))))

(define-derived-mode yagi-mode prog-mode "YAGI"
  "Major mode for YAGI programs."
  (setq-local comment-start "// ")
  (setq-local comment-end "")
  (setq-local comment-start-skip "//+\\s-*")
  (setq-local indent-tabs-mode nil)
  (setq-local tab-width 2)
  (setq-local font-lock-defaults '(yagi-font-lock-keywords)))

(defconst yagi--bison-re "^[ \t]*%"
  "A Yacc/Bison line: %%, %{ or a %directive. YAGI has no %.")

(defconst yagi--yagi-re
  (concat "^[ \t]*\\(?:\\(?:fluent\\|fact\\)[ \t]+[A-Za-z][A-Za-z0-9_]*[ \t]*[[;]"
          "\\|\\(?:action\\|proc\\|exogenous-event\\)[ \t]+[A-Za-z][A-Za-z0-9_]*[ \t]*("
          "\\|@include[ \t]+\""
          "\\|end[ \t]+\\(?:action\\|proc\\|exogenous-event\\|if\\|while\\|for\\|pick\\|choose\\|search\\)\\_>\\)")
  "A line that starts a YAGI declaration or closes a YAGI construct.")

(defun yagi-dot-y-buffer-p ()
  "Non-nil when the current `.y' buffer holds YAGI rather than Yacc/Bison."
  (and buffer-file-name
       (string-suffix-p ".y" buffer-file-name)
       (save-excursion
         (save-restriction
           (widen)
           (let ((case-fold-search nil)
                 (limit (min (point-max) (+ (point-min) 65536))))
             (goto-char (point-min))
             (and (not (re-search-forward yagi--bison-re limit t))
                  (progn (goto-char (point-min))
                         (re-search-forward yagi--yagi-re limit t))))))))

(add-to-list 'auto-mode-alist '("\\.yagi\\'" . yagi-mode))
;; magic-mode-alist is consulted before auto-mode-alist: Bison files keep bison/c mode.
(add-to-list 'magic-mode-alist '(yagi-dot-y-buffer-p . yagi-mode))

(with-eval-after-load 'eglot
  (add-to-list 'eglot-server-programs
               '(yagi-mode . ("yagi-lsp"
                              :initializationOptions
                              (:inlayHints (:enabled t)
                               :run (:backend "console" :choice "random")
                               :workspaceTrusted t)))))

(add-hook 'yagi-mode-hook
          (lambda ()
            (eglot-ensure)
            ;; format on save through the server, as in VS Code
            (add-hook 'before-save-hook
                      (lambda () (when (eglot-managed-p) (eglot-format-buffer)))
                      nil t)))

(provide 'yagi-mode)
;;; yagi-mode.el ends here

/*
 * External scanner for YAGI: the zero-width `missing_closer` and `missing_operand` tokens.
 *
 * Multi-word closers (`end while`, `end proc`, ...) are two tokens, and tree-sitter's error
 * recovery inserts at most one missing token, so a forgotten `end while` used to swallow the
 * rest of the enclosing procedure and the next declaration. Instead, where a construct could
 * be closed, this scanner looks ahead (without consuming anything): when the next word is
 * `end` followed by a *different* closer keyword, a declaration keyword, or the end of the
 * file, it emits a zero-width token that closes the construct. The tree then shows exactly
 * which construct is unclosed, and everything after it parses normally. Tools report every
 * `missing_closer` node as a syntax error.
 *
 * Likewise, where an operand (a value or set expression) is required but the next token can
 * only follow one (`;`, `,`, `end`, `then`, `do`, `such`, `else`, `or`, `and`, `implies`, a
 * declaration keyword, `@include`, the end of the file), it emits a zero-width
 * `missing_operand`, so half-typed code such as `f += ` before `end proc` stays one local
 * error. A closing `)` is deliberately not a trigger: an argument list may be empty.
 *
 * The scanner never fires during error recovery (tree-sitter then marks every external token
 * valid; the sentinel detects that), so it cannot make recovery worse.
 */

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "tree_sitter/parser.h"

enum TokenType {
  UNCLOSED_ACTION,
  UNCLOSED_PROC,
  UNCLOSED_EVENT,
  UNCLOSED_SENSE,
  UNCLOSED_IF,
  UNCLOSED_WHILE,
  UNCLOSED_FOR,
  UNCLOSED_PICK,
  UNCLOSED_CHOOSE,
  UNCLOSED_SEARCH,
  MISSING_OPERAND,
  ERROR_SENTINEL,
};

/* The keyword that follows `end` to close each construct, indexed by TokenType. */
static const char *const CLOSER_KEYWORDS[] = {
    "action", "proc", "exogenous-event", "sense", "if",
    "while",  "for",  "pick",            "choose", "search",
};

/* Words that can follow an operand but never begin one. */
static const char *const AFTER_OPERAND_KEYWORDS[] = {
    "end", "then", "do", "such", "else", "or", "and", "implies",
};

/* Words that can only begin a top-level item, so they end every open construct. */
static const char *const DECLARATION_KEYWORDS[] = {
    "fluent", "fact", "action", "proc", "exogenous-event", "sense",
};

enum { MAX_WORD = 32 };

void *tree_sitter_yagi_external_scanner_create(void) { return NULL; }
void tree_sitter_yagi_external_scanner_destroy(void *payload) { (void)payload; }
unsigned tree_sitter_yagi_external_scanner_serialize(void *payload, char *buffer) {
  (void)payload;
  (void)buffer;
  return 0;
}
void tree_sitter_yagi_external_scanner_deserialize(void *payload, const char *buffer,
                                                   unsigned length) {
  (void)payload;
  (void)buffer;
  (void)length;
}

static bool is_space(int32_t c) {
  return c == ' ' || c == '\t' || c == '\f' || c == '\r' || c == '\n';
}

static bool is_word_char(int32_t c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         c == '_' || c == '-';
}

/* Advances past whitespace and comments. Returns false if a `/` did not start a comment. */
static bool skip_trivia(TSLexer *lexer) {
  for (;;) {
    if (is_space(lexer->lookahead)) {
      lexer->advance(lexer, false);
    } else if (lexer->lookahead == '/') {
      lexer->advance(lexer, false);
      if (lexer->lookahead == '/') {
        while (!lexer->eof(lexer) && lexer->lookahead != '\n') lexer->advance(lexer, false);
      } else if (lexer->lookahead == '*') {
        lexer->advance(lexer, false);
        bool star = false;
        while (!lexer->eof(lexer)) {
          int32_t c = lexer->lookahead;
          lexer->advance(lexer, false);
          if (star && c == '/') break;
          star = c == '*';
        }
      } else {
        return false;
      }
    } else {
      return true;
    }
  }
}

/* Reads a word into `word` (NUL-terminated, truncated); returns its length. */
static unsigned read_word(TSLexer *lexer, char word[MAX_WORD + 1]) {
  unsigned length = 0;
  while (is_word_char(lexer->lookahead)) {
    if (length < MAX_WORD) word[length] = (char)lexer->lookahead;
    length++;
    lexer->advance(lexer, false);
  }
  word[length < MAX_WORD ? length : MAX_WORD] = '\0';
  return length;
}

static bool is_declaration_keyword(const char *word) {
  for (unsigned i = 0; i < sizeof DECLARATION_KEYWORDS / sizeof *DECLARATION_KEYWORDS; i++) {
    if (strcmp(word, DECLARATION_KEYWORDS[i]) == 0) return true;
  }
  return false;
}

/* True when what follows cannot continue or properly close the construct `expected`. */
static bool construct_ends_here(TSLexer *lexer, const char *expected) {
  if (!skip_trivia(lexer)) return false;
  if (lexer->eof(lexer)) return true;
  if (lexer->lookahead == '@') return true; /* @include: top level only */
  char word[MAX_WORD + 1];
  if (read_word(lexer, word) == 0) return false;
  if (strcmp(word, "end") == 0) {
    if (!skip_trivia(lexer)) return true;
    if (lexer->eof(lexer)) return true;
    char closer[MAX_WORD + 1];
    read_word(lexer, closer);
    return strcmp(closer, expected) != 0;
  }
  return is_declaration_keyword(word);
}

static bool is_after_operand_keyword(const char *word) {
  for (unsigned i = 0; i < sizeof AFTER_OPERAND_KEYWORDS / sizeof *AFTER_OPERAND_KEYWORDS; i++) {
    if (strcmp(word, AFTER_OPERAND_KEYWORDS[i]) == 0) return true;
  }
  return false;
}

/* True when what follows cannot begin an operand. */
static bool operand_missing_here(TSLexer *lexer) {
  if (!skip_trivia(lexer)) return false;
  if (lexer->eof(lexer)) return true;
  int32_t c = lexer->lookahead;
  if (c == ';' || c == ',' || c == '@') return true;
  char word[MAX_WORD + 1];
  if (read_word(lexer, word) == 0) return false;
  return is_after_operand_keyword(word) || is_declaration_keyword(word);
}

bool tree_sitter_yagi_external_scanner_scan(void *payload, TSLexer *lexer,
                                            const bool *valid_symbols) {
  (void)payload;
  if (valid_symbols[ERROR_SENTINEL]) return false;
  if (valid_symbols[MISSING_OPERAND]) {
    lexer->mark_end(lexer); /* zero width */
    if (operand_missing_here(lexer)) {
      lexer->result_symbol = MISSING_OPERAND;
      return true;
    }
    return false;
  }
  for (unsigned type = UNCLOSED_ACTION; type <= UNCLOSED_SEARCH; type++) {
    if (!valid_symbols[type]) continue;
    lexer->mark_end(lexer); /* zero width: we only look ahead */
    if (construct_ends_here(lexer, CLOSER_KEYWORDS[type])) {
      lexer->result_symbol = (TSSymbol)type;
      return true;
    }
    return false;
  }
  return false;
}

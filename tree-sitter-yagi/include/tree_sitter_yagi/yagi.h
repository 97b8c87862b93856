#ifndef TREE_SITTER_YAGI_H
#define TREE_SITTER_YAGI_H

#include <tree_sitter/api.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The YAGI language, generated from grammar.js. */
const TSLanguage *tree_sitter_yagi(void);

#ifdef __cplusplus
}
#endif

#endif

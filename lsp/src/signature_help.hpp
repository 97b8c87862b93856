#pragma once

// textDocument/signatureHelp: inside the argument list of a call (found by the syntax layer's
// call_at, so also while the call is still being typed), the callee's signature from the
// semantic model with its doc comment, parameter label offsets and the active parameter.

#include "analysis.hpp"
#include "convert.hpp"
#include "document.hpp"

namespace yagi::lsp {

/// The signatureHelpProvider capability: triggered by `(` and `,`, retriggered by `,`.
json signature_help_options();

/// A SignatureHelp, or null outside a call or for a name that is no action, procedure or
/// exogenous event.
json signature_help(const Analysis& analysis, const Document& document, uint32_t offset);

}  // namespace yagi::lsp

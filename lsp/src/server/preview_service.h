// mcl/preview: the generated scene (PreviewOutcome from the generator hook) translated into the
// protocol's answer: the .glb as base64, parts and containers with their source ranges, or the
// first error with its place.
#pragma once
#include <functional>
#include <string>

#include "mcl/lsp/preview.h"
#include "mcl/lsp/protocol/types.h"

namespace mcl::lsp {

// The request the generator hook receives, from the client's params.
PreviewRequest previewRequestOf(const protocol::PreviewParams& params);

// Answers a preview of `program`, the program covering the open document `path`. A program with
// errors is not generated: its first error is the answer. `uriOf` spells a path as the client does.
protocol::PreviewResult previewOf(const Program& program, const std::string& path, ColumnUnit unit,
                                  const PreviewGenerator& generator, const PreviewRequest& request,
                                  const std::function<std::string(const std::string&)>& uriOf);

// RFC 4648 base64 with padding.
std::string base64(const std::string& bytes);

}  // namespace mcl::lsp

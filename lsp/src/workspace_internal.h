// Helpers shared by the Workspace's source files: AST walks and the document record.
#pragma once
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "mcl/lang/ast.h"
#include "mcl/lsp/workspace.h"

namespace mcl::lsp {

struct Workspace::Document {
  std::string path;
  std::string text;
  LineIndex lines;  // views `text`: rebuilt after every change
  std::int64_t version = 0;
  // Its own analysis as a root file; stays empty while another open document includes it.
  std::unique_ptr<Program> program;
  // The findings of that analysis before project::finalize: what reanalyze() takes over, so that
  // a patched analysis starts from the analysis's own findings, not from finalized ones (which
  // would gain a second MCL111 for each unused suppression on every patch).
  std::vector<Diagnostic> analysisFindings;
  bool dirty = true;
  std::set<std::string> files;   // every file of its last program (itself and its includes)
  std::set<std::string> models;  // every model part path its last program resolved
  std::size_t refusedBytes = 0;  // non-zero: the editor's text has this size, over a limit, and is not held
  void setText(std::string newText) {
    text = std::move(newText);
    lines = LineIndex(text);
  }
};

namespace walk {

// Every expression of a file or of one declaration, parents first.
void forEachExpr(const ast::File& tree, const std::function<void(const ast::Expr&)>& fn);
void forEachExpr(const ast::Decl& decl, const std::function<void(const ast::Expr&)>& fn);
// Every expression of one rule body: conditions, call arguments (rule calls' too), quantities.
void forEachExprIn(const ast::RuleDecl& rule, const std::function<void(const ast::Expr&)>& fn);
// Every built-in call of every rule body, or of one declaration's.
void forEachCall(const ast::File& tree, const std::function<void(const ast::Call&, const ast::RuleDecl&)>& fn);
void forEachCall(const ast::Decl& decl, const std::function<void(const ast::Call&, const ast::RuleDecl&)>& fn);
// The declarations whose nodes may touch `offset`, in order: every node lies between the start
// of its declaration and the start of the next one (a broken declaration's nodes may reach past
// its own end, never into the next), so a query at a cursor walks only these, not the file.
std::vector<const ast::Decl*> declarationsAt(const ast::File& tree, std::uint32_t offset);

}  // namespace walk

}  // namespace mcl::lsp

// Hover, go-to, references, rename, symbols and the other queries that read a finished analysis.
#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

#include "mcl/lang/builtins.h"
#include "mcl/lang/fixes.h"
#include "mcl/lang/format.h"
#include "mcl/lang/tokens.h"
#include "mcl/lsp/workspace.h"
#include "local_names.h"
#include "workspace_internal.h"

namespace mcl::lsp {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string attributeSummary(const Symbol& s) {
  std::string text = std::string(ast::attrTypeName(s.type));
  if (s.type == ast::AttrType::Enum) {
    if (s.enumValues.empty()) return text + " without values";
    const auto at = static_cast<std::size_t>(s.defaultValue);
    return text + " `" + local::enumValueList(s) + "`, default `" +
           (at < s.enumValues.size() ? s.enumValues[at] : s.enumValues.front()) + "`";
  }
  if (s.hasRange) text += " in [" + number(s.min) + ", " + number(s.max) + "]";
  if (s.type == ast::AttrType::Bool)
    text += ", default " + std::string(s.defaultValue != 0 ? "true" : "false");
  else
    text += ", default " + number(s.defaultValue);
  return text;
}

std::string modelPathOf(const Program& program, const Symbol& s) {
  if (!s.resolvedPath.empty()) return s.resolvedPath;
  return std::string();
}

std::string position(const std::array<float, 3>& p) {
  return "(" + number(p[0]) + ", " + number(p[1]) + ", " + number(p[2]) + ")";
}

std::string overloadList(std::string_view callee) {
  std::string text;
  auto overloads = overloadsOf(callee);
  for (const auto* o : overloads) text += "- `" + o->label() + "`\n";
  if (!overloads.empty()) text += "\n" + std::string(overloads.front()->summary);
  return text;
}

std::string mathSignature(const MathFunction& f) {
  std::string text = std::string(f.name) + "(";
  for (std::size_t i = 0; i < f.params.size(); ++i) text += (i ? ", " : "") + std::string(f.params[i]);
  return text + ")";
}

bool isDimension(const std::string& name) { return name == "width" || name == "height" || name == "length"; }

}  // namespace

std::optional<Workspace::Located> Workspace::locate(const std::string& path, LineColumn at) {
  Document* doc = find(path);
  if (!doc) return std::nullopt;
  const Program& prog = *covering(*doc);
  auto fid = fileIn(prog, *doc);
  if (!fid) return std::nullopt;
  return Located{prog, *fid, offsetOf(*doc, at)};
}

std::optional<Workspace::SymbolUnderCursor> Workspace::symbolUnder(const std::string& path, LineColumn at) {
  auto located = locate(path, at);
  if (!located) return std::nullopt;
  auto hit = located->program.symbolAt(located->file, located->offset);
  if (!hit) return std::nullopt;
  const Symbol* s = located->program.symbol(hit->symbol);
  if (!s) return std::nullopt;
  return SymbolUnderCursor{*located, *hit, s};
}

std::optional<HoverView> Workspace::hover(const std::string& path, LineColumn at) {
  auto located = locate(path, at);
  if (!located) return std::nullopt;
  const Program& prog = located->program;
  const FileId fid = located->file;
  const std::uint32_t offset = located->offset;

  if (auto anchor = prog.anchorAt(fid, offset)) {
    const Symbol* model = prog.symbol(anchor->model);
    std::string text = "**anchor** `" + anchor->anchor + "`";
    if (model) {
      text += " of model `" + model->name + "`";
      if (model->info)
        if (const AnchorInfo* info = model->info->findAnchor(anchor->anchor))
          text += "\n\nposition " + position(info->position) + " m" +
                  (info->fromColorSet ? " (colour set)" : " (empty node)");
    }
    return HoverView{text, spanOf(prog, anchor->where)};
  }
  if (auto name = local::localNameAt(prog, fid, offset))
    return HoverView{local::hoverText(prog, *name), spanOf(prog, {name->where.file, name->where.range})};
  if (auto hit = prog.symbolAt(fid, offset)) {
    const Symbol* s = prog.symbol(hit->symbol);
    if (!s) return std::nullopt;
    std::string text;
    const std::string* docComment = s->decl && !s->decl->doc.empty() ? &s->decl->doc : nullptr;
    switch (s->kind) {
      case SymbolKind::Attribute:
        text = "**attr** `" + s->name + "`: " + attributeSummary(*s);
        if (s->origin == AttrOrigin::BuiltIn) text += "\n\nBuilt-in: the vehicle's size in metres.";
        if (s->origin == AttrOrigin::ShapeKey) text += "\n\nGeneric attribute from a model's shape key.";
        break;
      case SymbolKind::Model: {
        text = "**model** `" + s->name + "`";
        if (const auto* decl = s->decl ? ast::as<ast::ModelDecl>(*s->decl) : nullptr)
          text += " \"" + decl->path + "\"";
        std::string file = modelPathOf(prog, *s);
        if (!file.empty()) text += "\n\n`" + file + "`";
        if (s->info) {
          if (s->info->status == ModelInfo::Status::NotFound) text += "\n\nfile not found";
          if (s->info->status == ModelInfo::Status::Unreadable) text += "\n\ncannot be read: " + s->info->error;
          if (s->info->status == ModelInfo::Status::Ok) {
            text += "\n\n" + std::to_string(s->info->triangleCount) + " triangles, " +
                    std::to_string(s->info->vertexCount) + " vertices";
            if (!s->info->shapeKeys.empty()) {
              text += "\n\nshape keys:";
              for (const auto& key : s->info->shapeKeys) text += " `" + key + "`";
            }
            if (!s->info->anchors.empty()) {
              text += "\n\nanchors:";
              for (const auto& a : s->info->anchors) text += "\n- `" + a.name + "` " + position(a.position);
            }
          }
        }
        break;
      }
      case SymbolKind::Rule: {
        text = "**rule** `" + s->name + "`";
        if (const ast::RuleDecl* rule = local::ruleDeclOf(s); rule && !rule->params.empty())
          text = "**rule** `" + s->name + local::parameterList(*rule) + "`";
        if (hit->symbol == prog.start) text += " (start)";
        std::set<std::string> callers;
        std::size_t calls = 0;
        for (std::size_t caller = 0; caller < prog.callsOf.size(); ++caller)
          for (const auto& site : prog.callsOf[caller])
            if (site.call && site.call->rule == hit->symbol) {
              ++calls;
              if (const Symbol* c = prog.symbol(static_cast<SymbolId>(caller))) callers.insert(c->name);
            }
        text += "\n\n" + std::to_string(s->uses.size()) + (s->uses.size() == 1 ? " use" : " uses");
        if (!callers.empty()) {
          text += ", called from";
          for (const auto& name : callers) text += " `" + name + "`";
        }
        if (hit->symbol < prog.reachable.size() && !prog.reachable[hit->symbol]) text += "\n\nnot reachable from start";
        break;
      }
    }
    if (docComment) text += "\n\n" + *docComment;
    return HoverView{text, spanOf(prog, hit->where)};
  }
  // Built-in functions, maths functions, alignments, parent fields.
  std::optional<HoverView> found;
  const std::vector<const ast::Decl*> underCursor = walk::declarationsAt(prog.trees[fid], offset);
  for (const ast::Decl* decl : underCursor)
    walk::forEachCall(*decl, [&](const ast::Call& call, const ast::RuleDecl&) {
      if (!found && call.calleeRange.touches(offset) && isBuiltinCallee(call.callee))
        found = HoverView{"**built-in** `" + call.callee + "`\n\n" + overloadList(call.callee),
                          spanOf(prog, {fid, call.calleeRange})};
    });
  if (found) return found;
  auto hoverExpr = [&](const ast::Expr& e) {
    if (found) return;
    if (e.kind == ast::ExprKind::Call && e.nameRange().touches(offset))
      if (const MathFunction* f = findMathFunction(e.name))
        found = HoverView{"**function** `" + mathSignature(*f) + "`\n\n" + f->summary, spanOf(prog, {fid, e.nameRange()})};
    if (e.kind == ast::ExprKind::Name && e.range().touches(offset))
      if (const AlignmentName* a = findAlignment(e.name)) {
        static const char* axes[] = {"x", "y", "z"};
        std::string where = a->axis < 0 ? "centred on every axis" : std::string("aligns on ") + axes[a->axis];
        found = HoverView{"**alignment** `" + e.name + "`: " + where, spanOf(prog, {fid, e.range()})};
      }
    if (e.kind == ast::ExprKind::ParentField && e.memberRange().touches(offset))
      found = HoverView{"`parent." + e.member + "`: the " + e.member + " in metres of the container this rule runs in",
                        spanOf(prog, {fid, e.range()})};
    if (e.kind == ast::ExprKind::Variable && e.range().touches(offset) &&
        (e.role == ast::VariableRole::Index || e.role == ast::VariableRole::Count))
      found = HoverView{e.role == ast::VariableRole::Index ? "`index`: 0 … count-1 inside a quantified call"
                                                           : "`count`: the quantity of the enclosing quantified call",
                        spanOf(prog, {fid, e.range()})};
  };
  for (const ast::Decl* decl : underCursor) walk::forEachExpr(*decl, hoverExpr);
  if (found) return found;
  for (const ast::Decl* decl : underCursor) {
    if (const auto* inc = ast::as<ast::IncludeDecl>(*decl); inc && inc->pathRange.touches(offset))
      return HoverView{"`" + resolveRelative(path, inc->path) + "`", spanOf(prog, {fid, inc->pathRange})};
    if (const auto* model = ast::as<ast::ModelDecl>(*decl); model && model->pathRange.touches(offset)) {
      SymbolId id = prog.lookup(SymbolKind::Model, model->name);
      const Symbol* s = prog.symbol(id);
      std::string file = s ? modelPathOf(prog, *s) : std::string();
      if (!file.empty()) return HoverView{"`" + file + "`", spanOf(prog, {fid, model->pathRange})};
    }
  }
  return std::nullopt;
}

namespace {

std::string modelFileFor(const std::string& fromFile, const std::string& written) {
  std::string path = resolveRelative(fromFile, written);
  auto slash = path.find_last_of('/');
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) path += ".dae";
  return path;
}

}  // namespace

std::vector<Span> Workspace::definition(const std::string& path, LineColumn at) {
  auto located = locate(path, at);
  if (!located) return {};
  const Program& prog = located->program;
  const FileId fid = located->file;
  const std::uint32_t offset = located->offset;
  const std::string& filePath = prog.file(fid).path;
  for (const auto& decl : prog.trees[fid].decls) {
    if (const auto* inc = ast::as<ast::IncludeDecl>(*decl); inc && inc->pathRange.touches(offset))
      return {Span{resolveRelative(filePath, inc->path), {}, {}}};
    if (const auto* model = ast::as<ast::ModelDecl>(*decl); model && model->pathRange.touches(offset)) {
      const Symbol* s = prog.symbol(prog.lookup(SymbolKind::Model, model->name));
      std::string target = s && !s->resolvedPath.empty() ? s->resolvedPath : modelFileFor(filePath, model->path);
      return {Span{target, {}, {}}};
    }
  }
  if (auto anchor = prog.anchorAt(fid, offset)) {
    // The anchor lives in the part file; its model's declaration is the nearest place in MCL.
    if (const Symbol* s = prog.symbol(anchor->model))
      if (s->definition.file != kNoFile) return {spanOf(prog, s->definition)};
  }
  if (auto name = local::localNameAt(prog, fid, offset)) {
    auto all = local::occurrencesOf(prog, *name);
    if (!all.empty() && all.front().isDefinition) return {spanOf(prog, {all.front().file, all.front().range})};
    return {};
  }
  if (auto hit = prog.symbolAt(fid, offset)) {
    const Symbol* s = prog.symbol(hit->symbol);
    if (s && s->definition.file != kNoFile) return {spanOf(prog, s->definition)};
  }
  return {};
}

std::vector<Span> Workspace::references(const std::string& path, LineColumn at, bool includeDeclaration) {
  if (auto located = locate(path, at))
    if (auto name = local::localNameAt(located->program, located->file, located->offset)) {
      std::vector<Span> out;
      for (const auto& o : local::occurrencesOf(located->program, *name))
        if (includeDeclaration || !o.isDefinition) out.push_back(spanOf(located->program, {o.file, o.range}));
      return out;
    }
  auto under = symbolUnder(path, at);
  if (!under) return {};
  const Program& prog = under->at.program;
  const Symbol* s = under->symbol;
  std::vector<Span> out;
  if (includeDeclaration && s->definition.file != kNoFile) out.push_back(spanOf(prog, s->definition));
  for (const auto& use : s->uses) out.push_back(spanOf(prog, use));
  return out;
}

std::vector<HighlightView> Workspace::highlights(const std::string& path, LineColumn at) {
  if (auto located = locate(path, at))
    if (auto name = local::localNameAt(located->program, located->file, located->offset)) {
      std::vector<HighlightView> out;
      for (const auto& o : local::occurrencesOf(located->program, *name))
        if (o.file == located->file) out.push_back({spanOf(located->program, {o.file, o.range}), o.isDefinition});
      return out;
    }
  auto under = symbolUnder(path, at);
  if (!under) return {};
  const Program& prog = under->at.program;
  const Symbol* s = under->symbol;
  std::vector<HighlightView> out;
  if (s->definition.file == under->at.file) out.push_back({spanOf(prog, s->definition), true});
  for (const auto& use : s->uses)
    if (use.file == under->at.file) out.push_back({spanOf(prog, use), false});
  return out;
}

std::optional<RenameTarget> Workspace::prepareRename(const std::string& path, LineColumn at) {
  if (auto located = locate(path, at))
    if (auto name = local::localNameAt(located->program, located->file, located->offset))
      return RenameTarget{spanOf(located->program, {name->where.file, name->where.range}), name->name};
  auto under = symbolUnder(path, at);
  if (!under) return std::nullopt;
  const Symbol* s = under->symbol;
  if (s->definition.file == kNoFile) return std::nullopt;  // built-ins have no declaration to rename
  if (s->kind == SymbolKind::Attribute && (s->origin != AttrOrigin::Declared || isDimension(s->name)))
    return std::nullopt;
  return RenameTarget{spanOf(under->at.program, under->hit.where), s->name};
}

std::vector<Edit> Workspace::rename(const std::string& path, LineColumn at, const std::string& newName) {
  if (!find(path)) throw std::invalid_argument("the document is not open");
  if (auto located = locate(path, at))
    if (auto name = local::localNameAt(located->program, located->file, located->offset)) {
      const std::string refusal = local::renameRefusal(located->program, *name, newName);
      if (!refusal.empty()) throw std::invalid_argument(refusal);
      std::vector<Edit> edits;
      for (const auto& o : local::occurrencesOf(located->program, *name))
        edits.push_back({spanOf(located->program, {o.file, o.range}), newName});
      return edits;
    }
  auto under = symbolUnder(path, at);
  if (!under) throw std::invalid_argument("there is no rule, model, attribute, parameter or enum value here to rename");
  const Program& prog = under->at.program;
  const Symbol* s = under->symbol;
  if (s->definition.file == kNoFile) throw std::invalid_argument("'" + s->name + "' is built in and cannot be renamed");
  if (s->kind == SymbolKind::Attribute) {
    if (s->origin == AttrOrigin::ShapeKey)
      throw std::invalid_argument("'" + s->name + "' is a shape key; rename it in the model file");
    if (isDimension(s->name)) throw std::invalid_argument("'" + s->name + "' is a built-in dimension");
    if (!isSingleToken(newName, TokenKind::Variable) || newName == "index" || newName == "count" ||
        findMathFunction(newName) || isBuiltinCallee(newName))
      throw std::invalid_argument("'" + newName + "' is not a valid attribute name (lower case, not a keyword or built-in)");
  } else {
    if (!isSingleToken(newName, TokenKind::Name) || findAlignment(newName))
      throw std::invalid_argument("'" + newName + "' is not a valid " +
                                  (s->kind == SymbolKind::Rule ? "rule" : "model") +
                                  " name (starts upper case, not an alignment)");
  }
  if (newName != s->name && prog.lookup(s->kind, newName) != kNoSymbol)
    throw std::invalid_argument("'" + newName + "' is already defined");
  std::vector<Edit> edits;
  edits.push_back({spanOf(prog, s->definition), newName});
  for (const auto& use : s->uses) edits.push_back({spanOf(prog, use), newName});
  return edits;
}

std::vector<SymbolView> Workspace::documentSymbols(const std::string& path) {
  auto located = locate(path, {});
  if (!located) return {};
  const Program& prog = located->program;
  const FileId fid = located->file;
  std::vector<SymbolView> out;
  for (const auto& decl : prog.trees[fid].decls) {
    SymbolView view;
    view.range = spanOf(prog, {fid, decl->range});
    view.selection = spanOf(prog, {fid, decl->nameRange});
    view.name = decl->name;
    switch (decl->kind) {
      case ast::DeclKind::Attr:
        view.category = SymbolCategory::Attribute;
        view.detail = ast::attrTypeName(static_cast<const ast::AttrDecl&>(*decl).type);
        break;
      case ast::DeclKind::Model:
        view.category = SymbolCategory::Model;
        view.detail = static_cast<const ast::ModelDecl&>(*decl).path;
        break;
      case ast::DeclKind::Include: {
        const auto& inc = static_cast<const ast::IncludeDecl&>(*decl);
        view.category = SymbolCategory::Include;
        view.name = "include \"" + inc.path + "\"";
        view.selection = spanOf(prog, {fid, inc.pathRange});
        break;
      }
      case ast::DeclKind::Start:
        view.category = SymbolCategory::Start;
        view.name = "start " + decl->name;
        break;
      case ast::DeclKind::Rule:
        view.category = SymbolCategory::Rule;
        view.detail = std::to_string(static_cast<const ast::RuleDecl&>(*decl).items.size()) + " items";
        break;
    }
    if (view.name.empty()) continue;  // a declaration the parser could not name
    out.push_back(std::move(view));
  }
  return out;
}

std::vector<SymbolView> Workspace::workspaceSymbols(const std::string& query) {
  auto lower = [](std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
  };
  // Subsequence match, the way editors filter symbol lists ("wh" finds "Wheel").
  auto matches = [&](const std::string& name) {
    std::string n = lower(name), q = lower(query);
    std::size_t at = 0;
    for (char c : q) {
      at = n.find(c, at);
      if (at == std::string::npos) return false;
      ++at;
    }
    return true;
  };
  std::vector<SymbolView> out;
  std::set<std::pair<std::string, std::string>> seen;  // (path, name) once, even when programs overlap
  for (const auto& path : openPaths()) {
    const Program* prog = program(path);
    if (!prog) continue;
    for (const auto& s : prog->symbols) {
      if (s.definition.file == kNoFile || !s.decl || !matches(s.name)) continue;
      SymbolView view;
      view.name = s.name;
      view.category = s.kind == SymbolKind::Rule    ? SymbolCategory::Rule
                      : s.kind == SymbolKind::Model ? SymbolCategory::Model
                                                    : SymbolCategory::Attribute;
      view.range = spanOf(*prog, {s.definition.file, s.decl->range});
      view.selection = spanOf(*prog, s.definition);
      if (!seen.insert({view.range.path, s.name}).second) continue;
      out.push_back(std::move(view));
    }
  }
  return out;
}

std::vector<FoldView> Workspace::foldingRanges(const std::string& path) {
  auto located = locate(path, {});
  if (!located) return {};
  const Program& prog = located->program;
  const FileId fid = located->file;
  const LineIndex& lines = prog.file(fid).lines;
  std::vector<FoldView> out;
  for (const auto& decl : prog.trees[fid].decls) {
    std::uint32_t a = lines.toLineColumn(decl->range.begin, unit_).line;
    std::uint32_t b = lines.toLineColumn(decl->range.end, unit_).line;
    if (b > a) out.push_back({a, b, false});
    // 1.2: a parameter list over several lines folds by itself.
    if (const auto* rule = ast::as<ast::RuleDecl>(*decl); rule && rule->paramsRange.size() > 0) {
      std::uint32_t p = lines.toLineColumn(rule->paramsRange.begin, unit_).line;
      std::uint32_t q = lines.toLineColumn(rule->paramsRange.end, unit_).line;
      if (q > p) out.push_back({p, q, false});
    }
  }
  // Calls whose arguments span lines: built-ins and, in 1.2, rules with arguments.
  auto foldArguments = [&](TextRange args) {
    std::uint32_t p = lines.toLineColumn(args.begin, unit_).line;
    std::uint32_t q = lines.toLineColumn(args.end, unit_).line;
    if (q > p) out.push_back({p, q, false});
  };
  walk::forEachCall(prog.trees[fid], [&](const ast::Call& call, const ast::RuleDecl&) { foldArguments(call.argsRange); });
  walk::forEachExpr(prog.trees[fid], [&](const ast::Expr& e) {
    if (e.kind == ast::ExprKind::Call && !e.function && e.symbol != kNoSymbol) foldArguments(e.range());
  });
  // Block comments, and runs of line comments on consecutive lines.
  std::optional<FoldView> run;
  for (const auto& c : prog.trees[fid].comments) {
    std::uint32_t a = lines.toLineColumn(c.range.begin, unit_).line;
    std::uint32_t b = lines.toLineColumn(c.range.end, unit_).line;
    if (c.block) {
      if (b > a) out.push_back({a, b, true});
      continue;
    }
    if (run && a == run->endLine + 1) {
      run->endLine = a;
      continue;
    }
    if (run && run->endLine > run->startLine) out.push_back(*run);
    run = FoldView{a, a, true};
  }
  if (run && run->endLine > run->startLine) out.push_back(*run);
  // One fold per start line, the widest: an editor folds from a line, and a call that starts on
  // its declaration's line adds nothing.
  std::sort(out.begin(), out.end(), [](const FoldView& x, const FoldView& y) {
    return x.startLine != y.startLine ? x.startLine < y.startLine : x.endLine > y.endLine;
  });
  out.erase(std::unique(out.begin(), out.end(), [](const FoldView& x, const FoldView& y) { return x.startLine == y.startLine; }),
            out.end());
  return out;
}

std::vector<Span> Workspace::selectionChain(const std::string& path, LineColumn at) {
  auto located = locate(path, at);
  if (!located) return {};
  const Program& prog = located->program;
  const FileId fid = located->file;
  const std::uint32_t offset = located->offset;
  std::vector<TextRange> ranges;
  auto consider = [&](TextRange r) {
    if (r.touches(offset) && r.size() > 0) ranges.push_back(r);
  };
  auto considerExpr = [&](const std::unique_ptr<ast::Expr>& e) {
    if (e) ast::forEachExpr(*e, [&](const ast::Expr& x) {
      consider(x.range());
      consider(x.nameRange());
      consider(x.memberRange());
    });
  };
  auto considerBranch = [&](const ast::Branch& b) {
    consider(b.range);
    consider(b.call.range);
    consider(b.call.calleeRange);
    consider(b.call.argsRange);
    for (const auto& arg : b.call.args) considerExpr(arg);
    considerExpr(b.quantity);
  };
  for (const auto& decl : prog.trees[fid].decls) {
    if (!decl->range.touches(offset)) continue;
    consider(decl->range);
    consider(decl->nameRange);
    if (const auto* attr = ast::as<ast::AttrDecl>(*decl)) {
      consider(attr->argsRange);
      for (const auto& a : attr->args) considerExpr(a);
    }
    if (const auto* rule = ast::as<ast::RuleDecl>(*decl))
      for (const auto& item : rule->items) {
        if (!item.range.touches(offset)) continue;
        consider(item.range);
        considerExpr(item.condition);
        considerBranch(item.then);
        if (item.otherwise) considerBranch(*item.otherwise);
      }
    if (const auto* model = ast::as<ast::ModelDecl>(*decl)) consider(model->pathRange);
    if (const auto* inc = ast::as<ast::IncludeDecl>(*decl)) consider(inc->pathRange);
  }
  consider({0, static_cast<std::uint32_t>(prog.file(fid).text.size())});
  // Innermost first; each range must contain the one before it.
  std::sort(ranges.begin(), ranges.end(), [](TextRange a, TextRange b) {
    return a.size() != b.size() ? a.size() < b.size() : a.begin < b.begin;
  });
  std::vector<Span> out;
  std::optional<TextRange> last;
  for (const auto& r : ranges) {
    if (last && (r == *last || r.begin > last->begin || r.end < last->end)) continue;
    out.push_back(spanOf(prog, {fid, r}));
    last = r;
  }
  if (out.empty()) out.push_back(Span{path, at, at});
  return out;
}

std::vector<CodeActionView> Workspace::codeActions(const std::string& path, LineColumn start, LineColumn end,
                                                   bool wantFixAll) {
  auto located = locate(path, {});
  if (!located) return {};
  const Program& prog = located->program;
  const FileId fid = located->file;
  const Document& doc = *find(path);
  std::uint32_t a = offsetOf(doc, start), b = offsetOf(doc, end);
  std::vector<CodeActionView> out;
  for (const auto& d : prog.diagnostics) {
    if (d.where.file != fid || d.fixes.empty()) continue;
    if (!(d.where.range.begin <= b && a <= d.where.range.end)) continue;
    DiagnosticView view = viewOf(prog, d);
    for (std::size_t i = 0; i < d.fixes.size(); ++i) {
      CodeActionView action;
      action.title = d.fixes[i].title;
      action.preferred = d.fixes[i].applicability == Applicability::Safe && i == 0;
      action.edits = view.fixes[i].edits;
      action.diagnostics.push_back(view);
      out.push_back(std::move(action));
    }
  }
  if (wantFixAll) {
    // The fixes mcl-check --fix would apply in one round, limited to this document.
    std::vector<ChosenFix> chosen = chooseFixes(prog.diagnostics, FixPolicy::SafeOnly);
    CodeActionView fixAll;
    fixAll.title = "Fix all safe MCL problems";
    fixAll.fixAll = true;
    for (const TextEdit& e : editsForFile(chosen, fid)) fixAll.edits.push_back({spanOf(prog, e.where), e.newText});
    for (const auto& c : chosen)
      if (prog.diagnostics[c.diagnostic].where.file == fid) fixAll.diagnostics.push_back(viewOf(prog, prog.diagnostics[c.diagnostic]));
    if (!fixAll.edits.empty()) out.push_back(std::move(fixAll));
  }
  return out;
}

std::vector<Edit> Workspace::format(const std::string& path, std::optional<std::pair<LineColumn, LineColumn>> range) {
  Document* doc = find(path);
  if (!doc) return {};
  if (range) {
    TextRange bytes{offsetOf(*doc, range->first), offsetOf(*doc, range->second)};
    if (bytes.end < bytes.begin) std::swap(bytes.begin, bytes.end);
    auto result = formatRange(doc->text, bytes);
    if (!result || doc->text.compare(result->range.begin, result->range.size(), result->newText) == 0) return {};
    return {Edit{Span{path, doc->lines.toLineColumn(result->range.begin, unit_), doc->lines.toLineColumn(result->range.end, unit_)},
                 result->newText}};
  }
  std::optional<std::string> formatted = formatSource(doc->text);
  if (!formatted || *formatted == doc->text) return {};
  LineColumn end = doc->lines.toLineColumn(static_cast<std::uint32_t>(doc->text.size()), unit_);
  return {Edit{Span{path, {0, 0}, end}, *formatted}};
}

std::vector<InlayHintView> Workspace::inlayHints(const std::string& path, LineColumn start, LineColumn end) {
  auto located = locate(path, {});
  if (!located) return {};
  const Program& prog = located->program;
  const FileId fid = located->file;
  const Document& doc = *find(path);
  std::uint32_t a = offsetOf(doc, start), b = offsetOf(doc, end);
  const LineIndex& lines = prog.file(fid).lines;
  std::vector<std::pair<std::uint32_t, std::string>> raw;
  auto hint = [&](const ast::Expr& arg, const char* name) {
    if (arg.range().begin < a || arg.range().begin > b) return;
    if ((arg.kind == ast::ExprKind::Variable || arg.kind == ast::ExprKind::Name) && arg.name == name) return;  // says it already
    raw.push_back({arg.range().begin, std::string(name) + ":"});
  };
  walk::forEachCall(prog.trees[fid], [&](const ast::Call& call, const ast::RuleDecl&) {
    if (!call.overload) return;
    for (std::size_t i = 0; i < call.args.size() && i < call.overload->params.size(); ++i) {
      const BuiltinParam& p = call.overload->params[i];
      // Names, alignments and anchors read as themselves; numbers need their meaning.
      if (call.args[i] && (p.kind == ValueKind::Number)) hint(*call.args[i], p.name);
    }
  });
  walk::forEachExpr(prog.trees[fid], [&](const ast::Expr& e) {
    // 1.2: `Doors(Cabin5, 5)` shows `cabin:` and `doors:`, every kind of argument alike: a rule's
    // parameters are the user's own, and their names say what each argument is for.
    if (e.kind == ast::ExprKind::Call && !e.function)
      if (const ast::RuleDecl* rule = local::ruleDeclOf(prog.symbol(e.symbol)))
        for (std::size_t i = 0; i < e.operands.size() && i < rule->params.size(); ++i)
          if (e.operands[i]) hint(*e.operands[i], rule->params[i].name.c_str());
    if (e.kind != ast::ExprKind::Call || !e.function || e.function->params.size() < 2) return;
    for (std::size_t i = 0; i < e.operands.size() && i < e.function->params.size(); ++i)
      if (e.operands[i]) hint(*e.operands[i], e.function->params[i]);
  });
  std::sort(raw.begin(), raw.end());
  std::vector<InlayHintView> out;
  for (auto& [at, label] : raw) out.push_back({lines.toLineColumn(at, unit_), std::move(label)});
  return out;
}

std::vector<LinkView> Workspace::documentLinks(const std::string& path) {
  auto located = locate(path, {});
  if (!located) return {};
  const Program& prog = located->program;
  const FileId fid = located->file;
  const std::string& filePath = prog.file(fid).path;
  std::vector<LinkView> out;
  auto inside = [](TextRange quoted) {
    // The link covers the path, not its quotes.
    if (quoted.size() >= 2) return TextRange{quoted.begin + 1, quoted.end - 1};
    return quoted;
  };
  for (const auto& decl : prog.trees[fid].decls) {
    if (const auto* inc = ast::as<ast::IncludeDecl>(*decl); inc && !inc->path.empty())
      out.push_back({spanOf(prog, {fid, inside(inc->pathRange)}), resolveRelative(filePath, inc->path)});
    if (const auto* model = ast::as<ast::ModelDecl>(*decl); model && !model->path.empty()) {
      const Symbol* s = prog.symbol(prog.lookup(SymbolKind::Model, model->name));
      std::string target = s && s->decl == decl.get() && !s->resolvedPath.empty() ? s->resolvedPath
                                                                                  : modelFileFor(filePath, model->path);
      out.push_back({spanOf(prog, {fid, inside(model->pathRange)}), target});
    }
  }
  return out;
}

std::vector<AttributeView> Workspace::attributes(const std::string& path) {
  Document* doc = find(path);
  if (!doc) return {};
  const Program& prog = *covering(*doc);
  std::vector<AttributeView> out;
  std::set<SymbolId> listed;
  auto addSymbol = [&](SymbolId id) {
    const Symbol* s = prog.symbol(id);
    if (!s || s->kind != SymbolKind::Attribute || !listed.insert(id).second) return;
    AttributeView view;
    view.name = s->name;
    view.type = s->type;
    view.hasRange = s->hasRange && s->type != ast::AttrType::Bool;
    view.min = s->min;
    view.max = s->max;
    view.defaultValue = s->defaultValue;
    view.enumValues = s->enumValues;
    view.origin = s->origin;
    view.group = isDimension(s->name) ? "Dimensions" : s->origin == AttrOrigin::ShapeKey ? "Shape keys" : "Attributes";
    if (s->decl) view.doc = s->decl->doc;
    out.push_back(std::move(view));
  };
  // Declarations in source order, an include's declarations where the include stands.
  std::set<FileId> visited;
  std::function<void(FileId)> walkFile = [&](FileId file) {
    if (file >= prog.trees.size() || !visited.insert(file).second) return;
    for (const auto& decl : prog.trees[file].decls) {
      if (const auto* inc = ast::as<ast::IncludeDecl>(*decl)) {
        if (auto target = prog.findFile(resolveRelative(prog.file(file).path, inc->path))) walkFile(*target);
        continue;
      }
      if (decl->kind != ast::DeclKind::Attr) continue;
      SymbolId id = prog.lookup(SymbolKind::Attribute, decl->name);
      const Symbol* s = prog.symbol(id);
      if (s && s->decl == decl.get()) addSymbol(id);
    }
  };
  walkFile(0);
  for (SymbolId id = 0; id < prog.symbols.size(); ++id)
    if (prog.symbols[id].kind == SymbolKind::Attribute && prog.symbols[id].origin == AttrOrigin::BuiltIn) addSymbol(id);
  std::vector<SymbolId> keys;
  for (SymbolId id = 0; id < prog.symbols.size(); ++id)
    if (prog.symbols[id].kind == SymbolKind::Attribute && prog.symbols[id].origin == AttrOrigin::ShapeKey) keys.push_back(id);
  std::sort(keys.begin(), keys.end(), [&](SymbolId x, SymbolId y) { return prog.symbols[x].name < prog.symbols[y].name; });
  for (SymbolId id : keys) addSymbol(id);
  // Declared attributes the walk missed (a file the include walk could not reach) still count.
  for (SymbolId id = 0; id < prog.symbols.size(); ++id) addSymbol(id);
  return out;
}

}  // namespace mcl::lsp

// The parameters pass (1.2): `cabin.front` in a rule with `model cabin` names an anchor of every
// model that can reach the parameter, through every chain of calls that forward it. Each model
// passed by name is checked at the call that passes it (MCL024), with a note at the use.
#include <algorithm>
#include <map>
#include <tuple>
#include <vector>

#include "analysis_internal.h"
#include "passes/pass.h"

namespace mcl::detail {

namespace {

// An anchor that a model parameter needs, and where the first rule on the way uses it.
struct NeededAnchor {
  SourceLocation use;
  std::string asWritten;  // `cabin.front`
};
using Needs = std::map<std::string, NeededAnchor>;  // by anchor name, in a stable order

struct ParameterKey {
  SymbolId rule;
  std::uint32_t parameter;
  bool operator<(const ParameterKey& o) const { return rule != o.rule ? rule < o.rule : parameter < o.parameter; }
};

// The rule a call names with arguments, and the argument list (null for a bare rule name).
const ast::Expr* ruleArgument(const ast::Call& call) {
  if (call.rule == kNoSymbol || call.ruleArg >= call.args.size() || !call.args[call.ruleArg]) return nullptr;
  const ast::Expr* arg = call.args[call.ruleArg].get();
  return arg->kind == ast::ExprKind::Call ? arg : nullptr;
}

const ast::RuleDecl* ruleDecl(const Program& program, SymbolId rule) {
  const Symbol* s = program.symbol(rule);
  return s && s->decl ? ast::as<ast::RuleDecl>(*s->decl) : nullptr;
}

// For every model parameter, the anchors it needs: its own `p.anchor` uses, then, to a fixpoint,
// what the parameters it is forwarded to need (recursion forwards in cycles; the sets only grow
// and are bounded by the anchors written in the program, so this ends).
std::map<ParameterKey, Needs> neededAnchors(const Program& program) {
  std::map<ParameterKey, Needs> needs;
  struct Forward {
    ParameterKey from, to;  // `to` receives what `from` needs
  };
  std::vector<Forward> forwards;
  for (SymbolId rule = 0; rule < program.callsOf.size(); ++rule) {
    const ast::RuleDecl* decl = ruleDecl(program, rule);
    if (!decl || decl->params.empty()) continue;
    const FileId file = program.symbols[rule].definition.file;
    for (const CallSite& site : program.callsOf[rule]) {
      const ast::Call& call = *site.call;
      if (call.modelParameter != ast::kNoIndex && !call.anchor.empty())
        for (const auto& arg : call.args)
          if (arg && arg->kind == ast::ExprKind::Anchor && arg->parameter == call.modelParameter)
            needs[{rule, call.modelParameter}].emplace(call.anchor, NeededAnchor{{file, arg->range()}, arg->name + "." + arg->member});
      const ast::Expr* args = ruleArgument(call);
      const ast::RuleDecl* callee = args ? ruleDecl(program, call.rule) : nullptr;
      if (!callee || callee->params.size() != args->operands.size()) continue;
      for (std::size_t i = 0; i < args->operands.size(); ++i) {
        const ast::Expr* operand = args->operands[i].get();
        if (operand && operand->role == ast::VariableRole::Parameter && callee->params[i].type == ast::ParamType::Model)
          forwards.push_back({{call.rule, static_cast<std::uint32_t>(i)}, {rule, operand->parameter}});
      }
    }
  }
  for (bool grew = true; grew;) {
    grew = false;
    for (const Forward& f : forwards) {
      const auto from = needs.find(f.from);
      if (from == needs.end()) continue;
      const Needs copy = from->second;  // copied: `f.to` may be `f.from` (a rule forwarding to itself)
      for (const auto& [anchor, need] : copy) grew = needs[f.to].emplace(anchor, need).second || grew;
    }
  }
  return needs;
}

// One finding per anchor use (docs/diagnostics.md, "Unknown is not absent"): a misspelt
// `part.hood_centre` fails for every model that reaches it, and is one mistake. The first call
// that passes an offending model carries the error; the others are notes.
struct Offence {
  FileId file;
  TextRange range;
  std::string model;
};
struct UseSite {
  std::string message;  // for the first offence
  NeededAnchor need;
  std::vector<Offence> offences;
};
using UseKey = std::tuple<FileId, std::uint32_t, std::uint32_t, std::string>;

}  // namespace

std::map<std::pair<SymbolId, std::uint32_t>, std::vector<ModelArrival>> modelsReachingParameters(const Program& program) {
  using Key = std::pair<SymbolId, std::uint32_t>;
  std::map<Key, std::vector<ModelArrival>> arrivals;
  std::vector<std::pair<Key, Key>> forwards;  // what the first receives, the second receives too
  for (SymbolId rule = 0; rule < program.callsOf.size(); ++rule) {
    const FileId file = program.symbols[rule].definition.file;
    for (const CallSite& site : program.callsOf[rule]) {
      const ast::Expr* args = ruleArgument(*site.call);
      const ast::RuleDecl* callee = args ? ruleDecl(program, site.call->rule) : nullptr;
      if (!callee || callee->params.size() != args->operands.size()) continue;
      for (std::size_t i = 0; i < args->operands.size(); ++i) {
        const ast::Expr* operand = args->operands[i].get();
        if (!operand || callee->params[i].type != ast::ParamType::Model) continue;
        const Key to{site.call->rule, static_cast<std::uint32_t>(i)};
        const Symbol* model = program.symbol(operand->symbol);
        if (operand->kind == ast::ExprKind::Name && model && model->kind == SymbolKind::Model)
          arrivals[to].push_back({operand->symbol, rule, {file, operand->range()}, {}});
        else if (operand->role == ast::VariableRole::Parameter)
          forwards.push_back({{rule, operand->parameter}, to});
      }
    }
  }
  // Each passing argument arrives once per parameter, so the sets are bounded and this ends.
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [from, to] : forwards) {
      const auto found = arrivals.find(from);
      if (found == arrivals.end()) continue;
      const std::vector<ModelArrival> copy = found->second;  // `to` may be `from` (recursion)
      std::vector<ModelArrival>& into = arrivals[to];
      for (ModelArrival a : copy) {
        const bool known = std::any_of(into.begin(), into.end(), [&](const ModelArrival& b) {
          return b.model == a.model && b.argument.file == a.argument.file && b.argument.range == a.argument.range;
        });
        if (known) continue;
        a.via.push_back(from.first);
        into.push_back(std::move(a));
        grew = true;
      }
    }
  }
  return arrivals;
}

void runParametersPass(PassContext& cx) {
  const Program& program = cx.program;
  const std::map<ParameterKey, Needs> needs = neededAnchors(program);
  if (needs.empty()) return;
  std::map<UseKey, UseSite> sites;
  std::vector<UseKey> order;  // in the order of the first offence
  for (SymbolId rule = 0; rule < program.callsOf.size(); ++rule) {
    for (const CallSite& site : program.callsOf[rule]) {
      const ast::Expr* args = ruleArgument(*site.call);
      const ast::RuleDecl* callee = args ? ruleDecl(program, site.call->rule) : nullptr;
      if (!callee || callee->params.size() != args->operands.size()) continue;
      const FileId file = program.symbols[rule].definition.file;
      for (std::size_t i = 0; i < args->operands.size(); ++i) {
        const ast::Expr* operand = args->operands[i].get();
        if (!operand || operand->kind != ast::ExprKind::Name || callee->params[i].type != ast::ParamType::Model) continue;
        const Symbol* model = program.symbol(operand->symbol);
        const auto needed = needs.find({site.call->rule, static_cast<std::uint32_t>(i)});
        if (!model || model->kind != SymbolKind::Model || needed == needs.end()) continue;
        if (!model->info || model->info->status != ModelInfo::Status::Ok) continue;  // MCL010/MCL011 say why
        for (const auto& [anchor, need] : needed->second) {
          if (model->info->findAnchor(anchor)) continue;
          const UseKey key{need.use.file, need.use.range.begin, need.use.range.end, anchor};
          auto [it, first] = sites.try_emplace(key);
          if (first) {
            order.push_back(key);
            std::vector<std::string> names;
            for (const auto& a : model->info->anchors) names.push_back(a.name);
            it->second.message = "model '" + model->name + "' has no anchor '" + anchor + "', which parameter '" +
                                 callee->params[i].name + "' of rule '" + callee->name + "' needs";
            it->second.message += names.empty() ? " (it has no anchors)" : " (its anchors: " + joinQuoted(names) + ")";
            it->second.need = need;
          }
          it->second.offences.push_back({file, operand->range(), model->name});
        }
      }
    }
  }
  for (const UseKey& key : order) {
    const UseSite& use = sites.at(key);
    const Offence& first = use.offences.front();
    std::string message = use.message;
    if (use.offences.size() > 1)
      message += "; " + std::to_string(use.offences.size() - 1) + " more " +
                 (use.offences.size() == 2 ? "call passes a model" : "calls pass models") + " without it";
    auto& d = cx.report(codes::UnknownAnchorOfArgument, first.file, first.range, message);
    cx.note(d, use.need.use.file, use.need.use.range, "the anchor is used here, as " + use.need.asWritten);
    for (std::size_t k = 1; k < use.offences.size(); ++k)
      cx.note(d, use.offences[k].file, use.offences[k].range,
              "model '" + use.offences[k].model + "', passed here, has no anchor '" + std::get<3>(key) + "' either");
  }
}

}  // namespace mcl::detail

#include "scenarios/reproduce/paper_items.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "engine/core/config.h"
#include "engine/core/error.h"

namespace ped::reproduce {

namespace {

using Kind = Agreement::Kind;

struct KindName {
  Kind kind;
  const char* name;
};
constexpr KindName kKinds[] = {{Kind::ratio_within, "ratio_within"}, {Kind::below, "below"},
                               {Kind::above, "above"},               {Kind::less_than, "less_than"},
                               {Kind::greater_than, "greater_than"}, {Kind::equals, "equals"}};

/// A scalar that reads as a number entirely ("15", "1.5e-3") is a number; anything else is text.
std::optional<double> as_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

Agreement read_agreement(const config::Value& a) {
  Agreement g;
  if (!a.is_map() || a.size() != 1) {
    if (a.present()) {
      a.error("expected exactly one rule: ratio_within, below, above, less_than, greater_than or equals");
      a.accept_all();
    } else {
      a.string();  // records the missing key
    }
    return g;
  }
  const std::string rule = a.keys().front();
  const config::Value v = a[rule];
  bool known = false;
  for (const auto& k : kKinds)
    if (rule == k.name) {
      g.kind = k.kind;
      known = true;
    }
  if (!known) {
    v.error("unknown rule (expected ratio_within, below, above, less_than, greater_than or equals)");
    v.accept_all();
    return g;
  }
  switch (g.kind) {
    case Kind::ratio_within: g.number = v.number(config::between(1.0, 1e6)); break;
    case Kind::below:
    case Kind::above: g.number = v.number(); break;
    case Kind::less_than:
    case Kind::greater_than: g.key = v.string(); break;
    case Kind::equals: g.text = v.string(); break;
  }
  return g;
}

PaperItem read_item(const config::Value& v, const std::set<std::string>& sections) {
  PaperItem it;
  it.id = v["id"].string();
  it.section = v["section"].string();
  if (!it.section.empty() && !sections.count(it.section))
    v["section"].error(fmt::format("unknown section '{}' (not in `sections`)", it.section));
  it.quantity = v["quantity"].string();
  it.unit = v["unit"].string_or("");
  const config::Value p = v["paper"];
  if (p.present() && p.is_scalar()) {
    const std::string text = p.yaml().Scalar();
    if (const auto x = as_number(text)) it.paper = p.number();
    else it.paper = p.string();
  } else {
    p.error("expected the paper's number or its statement (text)");
  }
  it.source = v["source"].string();
  it.ours = v["ours"].string();
  it.agree = read_agreement(v["agree"]);
  const config::Value margin = v["margin"];
  if (margin.present()) {
    it.agree.margin = margin.number(config::Range{0.0, 1.0, false, true, ""});
    if (it.agree.kind != Agreement::Kind::less_than && it.agree.kind != Agreement::Kind::greater_than)
      margin.error("only with less_than or greater_than");
  }
  it.check = v["check"].boolean_or(false);
  it.why = v["why"].string();
  return it;
}

}  // namespace

const char* to_string(Agreement::Kind k) {
  for (const auto& n : kKinds)
    if (n.kind == k) return n.name;
  return "?";
}

Paper load_paper(const std::string& name_or_file, const std::string& data_dir) {
  namespace fs = std::filesystem;
  const bool path = name_or_file.size() > 5 && name_or_file.substr(name_or_file.size() - 5) == ".yaml";
  const std::string file = path ? name_or_file : data_dir + "/papers/" + name_or_file + ".yaml";
  check(fs::exists(file), "paper '{}': no file {}", name_or_file, file);
  config::Document doc = config::Document::load(file);
  config::Value root = doc.root();
  Paper p;
  p.file = file;
  p.name = root["name"].string();
  if (p.name != fs::path(file).stem().string())
    root["name"].error(fmt::format("must equal the file stem '{}'", fs::path(file).stem().string()));
  p.title = root["title"].string();
  std::set<std::string> section_ids, item_ids;
  const config::Value secs = root["sections"];
  for (std::size_t i = 0; i < secs.size(); ++i) {
    const config::Value s = secs.at(i);
    PaperSection ps{s["id"].string(), s["title"].string(), s["text"].string_or("")};
    if (!section_ids.insert(ps.id).second) s["id"].error(fmt::format("duplicate section id '{}'", ps.id));
    p.sections.push_back(ps);
  }
  const config::Value items = root["items"];
  if (!items.is_sequence() || items.size() == 0) items.error("expected a list of at least one item");
  for (std::size_t i = 0; i < items.size(); ++i) {
    PaperItem it = read_item(items.at(i), section_ids);
    if (!item_ids.insert(it.id).second) items.at(i)["id"].error(fmt::format("duplicate item id '{}'", it.id));
    p.items.push_back(std::move(it));
  }
  doc.finish();
  return p;
}

std::vector<std::string> measured_keys(const Paper& p) {
  std::vector<std::string> keys;
  std::set<std::string> seen;
  for (const auto& it : p.items)
    for (const std::string& k : {it.ours, it.agree.key})
      if (!k.empty() && seen.insert(k).second) keys.push_back(k);
  return keys;
}

std::vector<ItemOutcome> evaluate(const Paper& p, const nlohmann::json& measured) {
  std::vector<ItemOutcome> out;
  const auto get = [&](const std::string& key) {
    const auto it = measured.find(key);
    return it == measured.end() ? nlohmann::json() : *it;
  };
  for (const auto& item : p.items) {
    ItemOutcome o;
    o.item = &item;
    o.ours = get(item.ours);
    if (!item.agree.key.empty()) o.other = get(item.agree.key);
    const bool num = o.ours.is_number();
    const double x = num ? o.ours.get<double>() : 0.0;
    if (num && std::holds_alternative<double>(item.paper)) {
      const double ref = std::get<double>(item.paper);
      o.difference = x - ref;
      if (ref != 0.0) o.relative = (x - ref) / std::abs(ref);
    }
    const Agreement& a = item.agree;
    switch (a.kind) {
      case Kind::ratio_within:
        if (num && std::holds_alternative<double>(item.paper)) {
          const double ref = std::get<double>(item.paper);
          const double lo = std::min(ref / a.number, ref * a.number), hi = std::max(ref / a.number, ref * a.number);
          o.agrees = x >= lo && x <= hi;
        }
        break;
      case Kind::below:
        if (num) o.agrees = x < a.number;
        break;
      case Kind::above:
        if (num) o.agrees = x > a.number;
        break;
      case Kind::less_than:
      case Kind::greater_than:
        if (num && o.other.is_number()) {
          const double y = o.other.get<double>(), m = a.margin * std::abs(y);
          o.agrees = a.kind == Kind::less_than ? x < y - m : x > y + m;
        }
        break;
      case Kind::equals:
        if (o.ours.is_string()) o.agrees = o.ours.get<std::string>() == a.text;
        break;
    }
    out.push_back(o);
  }
  return out;
}

std::string rule_text(const PaperItem& item) {
  const Agreement& a = item.agree;
  const std::string unit = item.unit.empty() || item.unit == "-" ? "" : " " + item.unit;
  switch (a.kind) {
    case Kind::ratio_within: return fmt::format("within a factor {:g} of the paper", a.number);
    case Kind::below: return fmt::format("< {:g}{}", a.number, unit);
    case Kind::above: return fmt::format("> {:g}{}", a.number, unit);
    case Kind::less_than:
      return "< " + a.key + (a.margin > 0.0 ? fmt::format(" by more than {:g} %", 100.0 * a.margin) : "");
    case Kind::greater_than:
      return "> " + a.key + (a.margin > 0.0 ? fmt::format(" by more than {:g} %", 100.0 * a.margin) : "");
    case Kind::equals: return "= " + a.text;
  }
  return "";
}

nlohmann::json outcome_json(const ItemOutcome& o) {
  const PaperItem& it = *o.item;
  nlohmann::json j;
  j["id"] = it.id;
  j["section"] = it.section;
  j["quantity"] = it.quantity;
  j["unit"] = it.unit;
  if (std::holds_alternative<double>(it.paper)) j["paper"] = std::get<double>(it.paper);
  else j["paper"] = std::get<std::string>(it.paper);
  j["source"] = it.source;
  j["ours_key"] = it.ours;
  j["ours"] = o.ours;
  if (!it.agree.key.empty()) {
    j["compared_with"] = it.agree.key;
    j["other"] = o.other;
  }
  j["difference"] = o.difference ? nlohmann::json(*o.difference) : nlohmann::json();
  j["relative_difference"] = o.relative ? nlohmann::json(*o.relative) : nlohmann::json();
  j["agree"] = !o.agrees ? "not measured" : *o.agrees ? "yes" : "no";
  j["rule"] = rule_text(it);
  j["check"] = it.check;
  if (!o.agrees || !*o.agrees) j["why"] = it.why;
  return j;
}

}  // namespace ped::reproduce

// The paper's results as data (data/papers/<name>.yaml) and their comparison with ours: `pedimpact reproduce paper`
// measures every quantity an item names (measure.h) and sets our value beside the paper's, the difference, whether
// the two agree and, where they do not, the known reason from the file. Pure: no runs, no files but the one read.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ped::reproduce {

/// How an item's agreement is decided (the file's `agree:` block).
struct Agreement {
  enum class Kind { ratio_within, below, above, less_than, greater_than, equals };
  Kind kind = Kind::ratio_within;
  double number = 0.0;  ///< ratio_within: f >= 1 [-]; below / above: the bound, in the item's unit
  std::string key;      ///< less_than / greater_than: the measured key compared with
  /// less_than / greater_than: the relative margin m [-] the difference must pass (ours < other - m |other|,
  /// ours > other + m |other|): an order within the model's resolution is no order (the file's `margin`, 0 if absent)
  double margin = 0.0;
  std::string text;     ///< equals: the expected text
};
const char* to_string(Agreement::Kind k);

/// One result of the paper beside one of ours.
struct PaperItem {
  std::string id;        ///< e.g. "figure13.hic15.hybrid"
  std::string section;   ///< a PaperSection id
  std::string quantity;  ///< what is compared, in words
  std::string unit;      ///< of the paper's and our value ("" for text) — the file's unit, also in paper.json
  std::variant<double, std::string> paper;  ///< the paper's number, or its statement
  std::string source;    ///< where in the paper
  std::string ours;      ///< the measured key (measure.h)
  Agreement agree;
  bool check = false;    ///< one of the issue's checks (reproduce exits 1 when it fails), not a paper number
  std::string why;       ///< the known reason, shown when they disagree
};

struct PaperSection {
  std::string id, title, text;
};

struct Paper {
  std::string name, title, file;
  std::vector<PaperSection> sections;
  std::vector<PaperItem> items;
};

/// Loads data/papers/<name>.yaml (or a path ending in .yaml). Every problem is reported together with
/// file:line:column and the key path (unknown keys, an unknown section, a duplicate id, an `agree` block with other
/// than one rule, ratio_within below 1); throws InputError.
Paper load_paper(const std::string& name_or_file, const std::string& data_dir = PED_DATA_DIR);

/// Every key an item reads from the measured values (`ours` and the key of less_than / greater_than).
std::vector<std::string> measured_keys(const Paper& p);

/// One item's outcome.
struct ItemOutcome {
  const PaperItem* item = nullptr;
  nlohmann::json ours;                ///< our value (number or text), null when not measured (e.g. never reached)
  nlohmann::json other;               ///< less_than / greater_than: the compared measured value (null if absent)
  std::optional<double> difference;   ///< ours - paper (numeric paper value) [the item's unit]
  std::optional<double> relative;     ///< (ours - paper) / |paper| [-]
  /// true / false; nullopt when a value is missing (ours or the compared one): "not measured" is not agreement.
  std::optional<bool> agrees;
};

/// Compares every item with `measured` (a flat object: key -> number, text or null).
std::vector<ItemOutcome> evaluate(const Paper& p, const nlohmann::json& measured);

/// One outcome as paper.json writes it: {id, section, quantity, unit, paper, source, ours, compared_with, other,
/// difference, relative_difference, agree ("yes" | "no" | "not measured"), rule, check, why (when not "yes")}.
nlohmann::json outcome_json(const ItemOutcome& o);

/// The rule in words, e.g. "within a factor 2 of the paper", "< 1.5 %", "< impact.passive.hic15".
std::string rule_text(const PaperItem& item);

}  // namespace ped::reproduce

// paper.html of `pedimpact reproduce paper`: per section of the paper file its items (the paper's value, ours, the
// difference, the rule, agreement and, where they disagree, why) and our curves of that figure (the paper's curves
// are not in its text, so they are not drawn). Made with scenarios/report.h like every other page.
#pragma once

#include <string>

#include "scenarios/reproduce/reproduce.h"
#include "scenarios/report.h"

namespace ped::reproduce {

/// The page's content (for tests: its sections, tables and plots).
scenarios::Report paper_report(const Reproduction& r);

/// Writes paper_report(r) to `path` (atomically).
void write_paper_html(const Reproduction& r, const std::string& path);

/// A value as the page prints it: numbers with 4 significant digits, text as it is, null as "n/a".
std::string format_value(const nlohmann::json& v);

}  // namespace ped::reproduce

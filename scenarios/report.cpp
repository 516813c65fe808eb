#include "scenarios/report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"

namespace ped::scenarios {

namespace {

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// JSON inside a <script> must not contain "</": escape it.
std::string script_safe(std::string s) {
  for (std::size_t p = 0; (p = s.find("</", p)) != std::string::npos; p += 3) s.replace(p, 2, "<\\/");
  return s;
}

nlohmann::json plot_json(const ReportPlot& p) {
  nlohmann::json j;
  j["title"] = p.title;
  j["x_label"] = p.x_label;
  j["y_label"] = p.y_label;
  j["equal_aspect"] = p.equal_aspect;
  j["shades"] = nlohmann::json::array();
  if (p.shade_x) j["shades"].push_back({p.shade_x->first, p.shade_x->second, p.shade_label, ""});
  for (const auto& sh : p.shades) j["shades"].push_back({sh.x0, sh.x1, sh.label, sh.color});
  j["series"] = nlohmann::json::array();
  for (const auto& s0 : p.series) {
    const ReportSeries s = decimate(s0);
    nlohmann::json pts = nlohmann::json::array();
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      // A non-finite value is a gap: the line breaks there (Chart.js spanGaps false).
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
        pts.push_back({{"x", nullptr}, {"y", nullptr}});
      else
        pts.push_back({{"x", s.x[i]}, {"y", s.y[i]}});
    }
    j["series"].push_back({{"label", s.label}, {"data", pts}, {"points_only", s.points_only}, {"color", s.color}});
  }
  return j;
}

/// One section: its heading, paragraph, table (the cells of a column headed "agree" get the row's mark colour) and the
/// container of its plots (filled by the script as "sec<k>").
std::string section_html(const ReportSection& sec, std::size_t k) {
  std::string h = "<section class=\"part\"><h2>" + html_escape(sec.title) + "</h2>\n";
  if (!sec.text.empty()) h += "<p>" + html_escape(sec.text) + "</p>\n";
  if (!sec.table.empty()) {
    std::size_t mark = sec.table.front().size();
    for (std::size_t c = 0; c < sec.table.front().size(); ++c)
      if (sec.table.front()[c] == "agree") mark = c;
    h += "<table class=\"part\">\n";
    for (std::size_t i = 0; i < sec.table.size(); ++i) {
      const std::string cls = i > 0 && i - 1 < sec.row_class.size() ? sec.row_class[i - 1] : "";
      h += cls.empty() ? "<tr>" : "<tr class=\"" + html_escape(cls) + "\">";
      for (std::size_t c = 0; c < sec.table[i].size(); ++c) {
        const char* tag = i == 0 ? "th" : "td";
        h += std::string("<") + tag + (i > 0 && c == mark ? " class=\"mark\"" : "") + ">" + html_escape(sec.table[i][c]) +
             "</" + tag + ">";
      }
      h += "</tr>\n";
    }
    h += "</table>\n";
  }
  return h + "<div class=\"grid\" id=\"sec" + std::to_string(k) + "\"></div></section>\n";
}

constexpr const char* kStyle = R"(
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:0;background:#f6f7f9;color:#1d2330}
header{background:#1d2330;color:#fff;padding:18px 28px}header h1{margin:0;font-size:22px}
header p{margin:4px 0 0;color:#b8c0d0;font-size:14px}
main{padding:18px 28px;max-width:1400px}
table.facts{border-collapse:collapse;background:#fff;box-shadow:0 1px 2px #0002;margin-bottom:18px}
table.facts td{padding:5px 14px;border-bottom:1px solid #e4e7ec;font-size:14px}
table.facts td:first-child{color:#555}table.facts td:last-child{font-weight:600;font-variant-numeric:tabular-nums}
table.compare th{padding:6px 14px;text-align:left;font-size:14px;border-bottom:2px solid #1d2330}
table.compare td{font-weight:600;font-variant-numeric:tabular-nums}table.compare td:first-child{font-weight:400}
.grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(560px,1fr));gap:16px}
.snaps{display:grid;grid-template-columns:repeat(auto-fill,minmax(300px,1fr));gap:12px;margin-top:16px}
.card{background:#fff;box-shadow:0 1px 2px #0002;padding:10px 12px;border-radius:4px}
.card h2{font-size:15px;margin:2px 0 8px}.card canvas{width:100%!important}
footer{padding:12px 28px;color:#666;font-size:12px}
section.part{margin-top:26px}section.part h2{font-size:18px;margin:0 0 6px}section.part p{max-width:1100px;font-size:14px;color:#333}
table.part{border-collapse:collapse;background:#fff;box-shadow:0 1px 2px #0002;margin:8px 0 14px;font-size:13px}
table.part th{padding:6px 10px;text-align:left;border-bottom:2px solid #1d2330}
table.part td{padding:5px 10px;border-bottom:1px solid #e4e7ec;vertical-align:top;max-width:520px}
tr.yes td.mark{color:#1b7f3b;font-weight:700}tr.no td.mark{color:#b3261e;font-weight:700}tr.na td.mark{color:#777}
tr.no{background:#fdf1f0}tr.na{background:#f4f4f4}
)";

constexpr const char* kScript = R"(
(function(){
  const palette=['#1f77b4','#d62728','#2ca02c','#ff7f0e','#9467bd','#8c564b','#e377c2','#7f7f7f','#bcbd22','#17becf'];
  const shadePlugin={id:'pedShade',beforeDatasetsDraw(chart){const s=chart.options.plugins.pedShade;if(!s||!s.ranges)return;
    const xa=chart.scales.x,ya=chart.scales.y,ctx=chart.ctx;
    s.ranges.forEach((r,k)=>{const x1=xa.getPixelForValue(r[0]),x2=xa.getPixelForValue(r[1]);ctx.save();
      ctx.globalAlpha=0.22;ctx.fillStyle=r[3]||'rgb(255,165,0)';ctx.fillRect(x1,ya.top,Math.max(x2-x1,1),ya.bottom-ya.top);
      ctx.globalAlpha=1;ctx.fillStyle=r[3]||'#a65f00';ctx.font='12px sans-serif';ctx.fillText(r[2]||'',x1+4,ya.top+14+14*k);
      ctx.restore();});}};
  window.pedCharts=[];window.pedErrors=window.pedErrors||[];
  function make(el,p){
    const datasets=p.series.map((s,i)=>({label:s.label,data:s.data,showLine:!s.points_only,pointRadius:s.points_only?5:0,
      pointStyle:s.points_only?'crossRot':'circle',borderWidth:s.points_only?2:1.6,
      borderColor:s.color||palette[i%palette.length],backgroundColor:s.color||palette[i%palette.length]}));
    const opts={animation:false,responsive:true,maintainAspectRatio:true,aspectRatio:p.equal_aspect?1.0:1.7,parsing:false,
      scales:{x:{type:'linear',title:{display:true,text:p.x_label}},y:{type:'linear',title:{display:true,text:p.y_label}}},
      plugins:{legend:{labels:{boxWidth:14,filter:item=>!!item.text}},pedShade:{ranges:p.shades}}};
    if(p.equal_aspect){let xs=[],ys=[];p.series.forEach(s=>s.data.forEach(d=>{xs.push(d.x);ys.push(d.y);}));
      if(xs.length){const x0=Math.min(...xs),x1=Math.max(...xs),y0=Math.min(...ys),y1=Math.max(...ys);
        const span=Math.max(x1-x0,y1-y0)*1.08+1e-9,cx=(x0+x1)/2,cy=(y0+y1)/2;
        opts.scales.x.min=cx-span/2;opts.scales.x.max=cx+span/2;opts.scales.y.min=cy-span/2;opts.scales.y.max=cy+span/2;}}
    const c=new Chart(el,{type:'scatter',data:{datasets},options:opts,plugins:[shadePlugin]});
    window.pedCharts.push({title:p.title,points:datasets.reduce((n,d)=>n+d.data.filter(q=>q.y!==null).length,0)});return c;}
  function fill(id,list){const root=document.getElementById(id);list.forEach(p=>{const card=document.createElement('div');
    card.className='card';const h=document.createElement('h2');h.textContent=p.title;card.appendChild(h);
    const cv=document.createElement('canvas');card.appendChild(cv);root.appendChild(card);make(cv,p);});}
  function status(){const el=document.getElementById('ped-status');
    el.textContent=JSON.stringify({charts:window.pedCharts,errors:window.pedErrors});}
  try{fill('plots',PED_REPORT.plots);fill('snaps',PED_REPORT.snapshots);
    (PED_REPORT.sections||[]).forEach((s,i)=>fill('sec'+i,s));document.body.dataset.ready='1';}
  catch(e){window.pedErrors.push(String(e));document.body.dataset.ready='error';}
  status();
})();
)";

}  // namespace

ReportSeries decimate(const ReportSeries& s, std::size_t max_points) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  if (n <= max_points || max_points < 4) return s;
  ReportSeries o = s;
  o.x.clear();
  o.y.clear();
  // Keep the minimum and maximum of each bucket (in time order) so peaks survive.
  const std::size_t buckets = max_points / 2;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t i0 = b * n / buckets, i1 = std::max(i0 + 1, (b + 1) * n / buckets);
    std::size_t imin = i0, imax = i0;
    for (std::size_t i = i0; i < i1; ++i) {
      if (s.y[i] < s.y[imin]) imin = i;
      if (s.y[i] > s.y[imax]) imax = i;
    }
    const std::size_t a = std::min(imin, imax), c = std::max(imin, imax);
    o.x.push_back(s.x[a]);
    o.y.push_back(s.y[a]);
    if (c != a) {
      o.x.push_back(s.x[c]);
      o.y.push_back(s.y[c]);
    }
  }
  return o;
}

void write_report(const Report& r, const std::string& path, const std::string& chart_js) {
  std::ifstream js(chart_js, std::ios::binary);
  if (!js)
    throw InputError(fmt::format("report: cannot read Chart.js at {} (install the Debian package libjs-chart.js)", chart_js));
  std::stringstream lib;
  lib << js.rdbuf();

  nlohmann::json data;
  data["plots"] = nlohmann::json::array();
  for (const auto& p : r.plots) data["plots"].push_back(plot_json(p));
  data["snapshots"] = nlohmann::json::array();
  for (const auto& p : r.snapshots) data["snapshots"].push_back(plot_json(p));
  data["sections"] = nlohmann::json::array();
  for (const auto& sec : r.sections) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& p : sec.plots) list.push_back(plot_json(p));
    data["sections"].push_back(list);
  }

  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" + html_escape(r.title) +
          "</title>\n<style>" + kStyle + "</style>\n";
  html += "<script>window.pedErrors=[];window.addEventListener('error',e=>window.pedErrors.push(String(e.message)));</script>\n";
  html += "<script>\n" + script_safe(lib.str()) + "\n</script>\n</head>\n<body>\n";
  html += "<header><h1>" + html_escape(r.title) + "</h1><p>" + html_escape(r.subtitle) + "</p></header>\n<main>\n";
  html += "<table class=\"facts\">\n";
  for (const auto& [k, v] : r.facts) html += "<tr><td>" + html_escape(k) + "</td><td>" + html_escape(v) + "</td></tr>\n";
  html += "</table>\n";
  if (!r.table.empty()) {
    html += "<table class=\"facts compare\">\n";
    for (std::size_t i = 0; i < r.table.size(); ++i) {
      html += "<tr>";
      for (const auto& c : r.table[i]) html += (i == 0 ? "<th>" : "<td>") + html_escape(c) + (i == 0 ? "</th>" : "</td>");
      html += "</tr>\n";
    }
    html += "</table>\n";
  }
  html += "<div class=\"grid\" id=\"plots\"></div>\n";
  if (!r.snapshots.empty()) html += "<h2 style=\"font-size:17px;margin:22px 0 0\">Kinematic snapshots</h2>\n";
  html += "<div class=\"snaps\" id=\"snaps\"></div>\n";
  for (std::size_t k = 0; k < r.sections.size(); ++k) html += section_html(r.sections[k], k);
  html += "</main>\n";
  html += "<footer>" + html_escape(r.footer) + "</footer>\n";
  // Machine-readable render status (charts drawn, points per chart, script errors) for automated checks.
  html += "<pre id=\"ped-status\" hidden></pre>\n";
  html += "<script>const PED_REPORT=" + script_safe(data.dump()) + ";</script>\n";
  html += "<script>" + std::string(kScript) + "</script>\n</body></html>\n";

  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(fmt::format("{}: cannot create the file", tmp));
    out << html;
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace ped::scenarios

#include "html_style.hpp"

#include "markup.hpp"

namespace hil::bench::report {

namespace {

constexpr std::string_view kStyle = R"(
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif;
       color: #1d232a; background: #f4f6f8; margin: 0; }
main { max-width: 960px; margin: 0 auto; padding: 18px 24px 40px; }
h1 { font-size: 22px; margin: 6px 0 12px; display: flex; align-items: center; gap: 12px; }
h2 { font-size: 17px; margin: 26px 0 8px; border-bottom: 1px solid #d5dbe1; padding-bottom: 4px; }
a { color: #1559b0; }
.nav { margin: 0; font-size: 13px; }
.badge { font-size: 13px; font-weight: 700; padding: 3px 10px; border-radius: 4px; color: #fff; }
.badge.pass, td.pass { background: #23863b; }
.badge.fail, td.fail { background: #c62828; }
.badge.inconclusive, td.inconclusive { background: #8a6d00; }
td.pass, td.fail, td.inconclusive { color: #fff; font-weight: 700; text-align: center; }
table { border-collapse: collapse; background: #fff; margin: 6px 0; }
th, td { border: 1px solid #d5dbe1; padding: 4px 9px; text-align: left; vertical-align: top; }
th { background: #e9edf1; font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.facts th { width: 170px; }
.failures { background: #fdecea; border: 1px solid #f5c2c0; border-radius: 4px; padding: 8px 14px;
            margin: 10px 0; }
.failures li { margin: 2px 0; }
.none { color: #69737d; font-style: italic; }
code { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 12.5px; }
svg.chart { display: block; background: #fff; border: 1px solid #d5dbe1; border-radius: 4px;
            margin: 10px 0; max-width: 100%; height: auto; }
svg .title { font-size: 14px; font-weight: 600; fill: #1d232a; }
svg .tick { font-size: 11px; fill: #4a545e; }
svg .axis-label { font-size: 12px; fill: #1d232a; }
svg .legend-label { font-size: 12px; fill: #1d232a; }
svg .grid { stroke: #e3e7eb; stroke-width: 1; }
svg .grid.zero { stroke: #9aa4ad; }
svg .frame { stroke: #7d8790; stroke-width: 1; }
svg .series { stroke-width: 1.8; stroke-linejoin: round; stroke-linecap: round; }
svg .fault { fill: #e53935; fill-opacity: 0.13; }
svg .fault-label { font-size: 11px; fill: #b71c1c; }
svg .step-boundary { stroke: #777; stroke-width: 1; stroke-dasharray: 4 3; }
svg .step-label { font-size: 11px; fill: #555; font-weight: 600; }
svg .pose { stroke: #fff; stroke-width: 1; }
)";

}  // namespace

std::string html_page(std::string_view title, std::string_view body) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         escape_text(title) + "</title>\n<style>" + std::string(kStyle) +
         "</style>\n</head>\n<body>\n<main>\n" + std::string(body) + "</main>\n</body>\n</html>\n";
}

}  // namespace hil::bench::report

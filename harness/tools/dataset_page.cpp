#include "harness/tools/dataset_page.hpp"

#include "harness/pictures/svg_plot.hpp"
#include "harness/tools/script_json.hpp"

namespace kinsim::harness {

namespace {

constexpr const char* kStyle = R"css(
body{font-family:sans-serif;margin:0;color:#222;background:#fafafa}
header{position:sticky;top:0;background:#fff;border-bottom:1px solid #ccc;padding:8px 16px;z-index:1}
h1{font-size:1.2em;margin:0 0 4px 0}
header p{margin:0 0 6px 0;color:#555}
label{margin-right:14px}
main{display:flex;align-items:flex-start}
main>div{flex:1}
#more{margin:0 12px 12px 12px}
#grid{display:flex;flex-wrap:wrap;gap:8px;padding:12px}
.sample{background:#fff;border:1px solid #ccc;border-radius:4px;padding:4px;cursor:pointer}
.sample.selected{border-color:#c40;box-shadow:0 0 0 2px #c40}
.sample img{display:inline-block;width:120px;height:90px;object-fit:contain;background:#000;margin-right:2px}
.sample .caption{font-size:12px;padding-top:2px}
[hidden]{display:none!important}
aside{position:sticky;top:80px;width:330px;max-height:calc(100vh - 100px);overflow:auto;margin:12px;background:#fff;border:1px solid #ccc;padding:8px}
pre{font-size:12px;margin:0;white-space:pre-wrap;word-break:break-all}
)css";

constexpr const char* kScript = R"js(
"use strict";
const data = JSON.parse(document.getElementById("dataset").textContent);
const facets = ["class", "split", "sensor"];
// Cards are made a page at a time: a large set (Caran's protocol is 35,136 samples) would
// otherwise cost the browser tens of seconds of layout before anything shows.
const pageSize = 300;
const grid = document.getElementById("grid");
const details = document.getElementById("details");
const count = document.getElementById("count");
const more = document.getElementById("more");
const cards = new Map();  // sample index -> its card, made on first show
let matching = [];        // indices of the samples the filters keep, in manifest order
let shown = 0;            // how many of them have their card in the grid
let selected = null;

function relativeUrl(path) {
  return path.split("/").map(encodeURIComponent).join("/");
}

function fillSelect(facet) {
  const select = document.getElementById("filter-" + facet);
  const values = [...new Set(data.samples.map(s => String(s[facet])))].sort();
  for (const value of ["", ...values]) {
    const option = document.createElement("option");
    option.value = value;
    option.textContent = value === "" ? "all" : value;
    select.appendChild(option);
  }
  select.addEventListener("change", applyFilters);
  return select;
}

// JSON with two-space indents, but arrays of numbers (poses, cam_K) on one line.
function pretty(value, indent) {
  if (Array.isArray(value) && value.every(v => typeof v === "number"))
    return "[" + value.join(", ") + "]";
  if (value === null || typeof value !== "object") return JSON.stringify(value);
  const inner = indent + "  ";
  const items = Array.isArray(value)
      ? value.map(v => inner + pretty(v, inner))
      : Object.keys(value).map(k => inner + JSON.stringify(k) + ": " + pretty(value[k], inner));
  if (items.length === 0) return Array.isArray(value) ? "[]" : "{}";
  const [open, close] = Array.isArray(value) ? ["[", "]"] : ["{", "}"];
  return open + "\n" + items.join(",\n") + "\n" + indent + close;
}

function makeCard(i) {
  const sample = data.samples[i];
  const card = document.createElement("div");
  card.className = "sample";
  for (const picture of sample.pictures) {
    const img = document.createElement("img");
    img.src = relativeUrl(picture.path);
    img.alt = picture.what;
    img.title = picture.what;
    img.loading = "lazy";
    card.appendChild(img);
  }
  const caption = document.createElement("div");
  caption.className = "caption";
  caption.textContent = sample.key + " (" + sample.class + ", " + sample.split + ")";
  card.appendChild(caption);
  // The address names the shown sample, so a link opens the page with it shown.
  card.addEventListener("click", () => { location.hash = encodeURIComponent(sample.key); });
  return card;
}

function cardOf(i) {
  if (!cards.has(i)) cards.set(i, makeCard(i));
  return cards.get(i);
}

function showMore() {
  const end = Math.min(matching.length, shown + pageSize);
  for (; shown < end; shown++) grid.appendChild(cardOf(matching[shown]));
  count.textContent = matching.length + " of " + data.samples.length + " samples" +
                      (shown < matching.length ? ", the first " + shown + " shown" : "");
  more.hidden = shown >= matching.length;
  more.textContent = "show " + Math.min(pageSize, matching.length - shown) + " more";
}

const selects = facets.map(fillSelect);

function applyFilters() {
  matching = [];
  data.samples.forEach((sample, i) => {
    if (facets.every((f, k) => selects[k].value === "" || String(sample[f]) === selects[k].value))
      matching.push(i);
  });
  grid.replaceChildren();
  shown = 0;
  showMore();
}

function showLinkedSample() {
  const key = decodeURIComponent(location.hash.slice(1));
  const i = data.samples.findIndex(s => s.key === key);
  if (i < 0) return;
  // Its card is marked where it is in the grid; a sample pages further on (or filtered out)
  // still shows its entry, without making every card before it.
  if (selected) selected.classList.remove("selected");
  selected = cardOf(i);
  selected.classList.add("selected");
  details.textContent = pretty(data.samples[i].record, "");
  if (selected.isConnected) selected.scrollIntoView({block: "nearest"});
}

document.title = data.title;
document.getElementById("title").textContent = data.title;
document.getElementById("summary").textContent = data.summary;
more.addEventListener("click", showMore);
applyFilters();
window.addEventListener("hashchange", showLinkedSample);
showLinkedSample();
)js";

}  // namespace

std::string dataset_page_html(const nlohmann::json& data) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>";
  html += xml_escape(data.value("title", std::string("dataset")));
  html += "</title>\n<style>";
  html += kStyle;
  html += "</style></head><body>\n<header><h1 id=\"title\"></h1><p id=\"summary\"></p>\n";
  for (const char* facet : {"class", "split", "sensor"})
    html +=
        std::string("<label>") + facet + " <select id=\"filter-" + facet + "\"></select></label>";
  html +=
      "<span id=\"count\"></span></header>\n<main><div><div id=\"grid\"></div>\n"
      "<button id=\"more\" hidden></button></div>\n"
      "<aside><pre id=\"details\">Click a sample to see its manifest entry.</pre></aside></main>\n"
      "<noscript>This page needs JavaScript to show the samples.</noscript>\n"
      "<script type=\"application/json\" id=\"dataset\">";
  html += json_for_script(data);
  html += "</script>\n<script>";
  html += kScript;
  html += "</script>\n</body></html>\n";
  return html;
}

}  // namespace kinsim::harness

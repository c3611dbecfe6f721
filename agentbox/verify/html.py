"""A self-contained HTML viewer of a trace: one file, no network resources.

It opens at the violating step of a counterexample (the last step of a path, the first of a
lasso's loop), with a jump list of the key steps (the violation, safety events, actions,
failures); a slider and the keys (arrows, Home, End, V) step through the trace. Each step shows
what the environment did, what the agent perceived, the event it selected and its category,
the plan with its unifier, the formula run with its bindings, the actions, the belief changes,
the world drawn (with the model's legend), the agent's mind and which atoms of the property
hold; what changed since the step before is highlighted, and the beliefs held at every step
(the static facts, a map say) are listed apart. The trace is embedded as JSON.
"""

from __future__ import annotations

import html
import json
from pathlib import Path
from typing import Any

__all__ = ["viewer", "write_viewer"]

_PAGE = r"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>__TITLE__</title>
<style>
  body { font-family: system-ui, sans-serif; margin: 1.5em; color: #222; max-width: 74em; }
  h1 { font-size: 1.3em; margin-bottom: 0.2em; }
  .says { margin-top: 0; color: #444; }
  code, pre { font-family: ui-monospace, Menlo, Consolas, monospace; }
  .formula { background: #f4f4f4; padding: 0.3em 0.6em; display: inline-block; }
  .controls { margin: 1em 0 0.5em 0; display: flex; align-items: center; gap: 0.8em; }
  #slider { flex: 1; }
  #jumps { margin: 0 0 1em 0; display: flex; flex-wrap: wrap; gap: 0.4em; align-items: center; }
  #jumps button { font-size: 0.85em; border: 1px solid #bbb; background: #fafafa; border-radius: 3px; cursor: pointer; }
  #jumps button.current { background: #dde8ff; border-color: #6b8fd6; }
  #jumps button.violation { border-color: #b00020; color: #b00020; }
  #jumps button.safety { border-color: #c77700; }
  .grid { display: grid; grid-template-columns: 1fr 1fr; gap: 1em; }
  section { border: 1px solid #ddd; border-radius: 4px; padding: 0.6em 0.9em; }
  section h2 { font-size: 1em; margin: 0 0 0.4em 0; color: #555; }
  section.changed { border-color: #6b8fd6; box-shadow: 0 0 0 1px #6b8fd6; }
  #world { font-size: 1.2em; line-height: 1.3; margin: 0; }
  #legend { font-size: 0.85em; color: #555; margin: 0.5em 0 0 0; padding: 0; list-style: none; max-height: none; }
  #legend code { font-weight: bold; }
  ul { margin: 0; padding-left: 1.2em; max-height: 18em; overflow-y: auto; }
  li.added { background: #e3f6e3; }
  li.removed { text-decoration: line-through; color: #a33; }
  li.changed { background: #fff3c4; }
  .true { color: #0a6d0a; font-weight: bold; }
  .false { color: #999; }
  .loop { background: #fff3c4; padding: 0.1em 0.4em; border-radius: 3px; }
  .verdict { font-weight: bold; color: #b00020; }
  .note { color: #666; font-size: 0.85em; }
  dt { font-weight: bold; float: left; width: 7em; clear: left; }
  dd { margin-left: 7.5em; margin-bottom: 0.2em; }
  details { margin-top: 1em; }
</style>
</head>
<body>
<h1 id="title"></h1>
<p class="says" id="says"></p>
<p><code class="formula" id="formula"></code> <span class="verdict" id="verdict"></span></p>
<div class="controls">
  <button id="prev" title="previous step (left arrow)">&larr;</button>
  <input type="range" id="slider" min="0" value="0">
  <button id="next" title="next step (right arrow)">&rarr;</button>
  <span>step <b id="step-number">0</b> of <span id="step-count"></span></span>
  <span id="loop-mark"></span>
</div>
<nav id="jumps" aria-label="key steps"><span class="note">Key steps:</span></nav>
<div class="grid">
  <section id="step-section"><h2>This step</h2><dl id="details"></dl></section>
  <section id="world-section"><h2>The world</h2><pre id="world"></pre><ul id="legend"></ul></section>
  <section><h2>Atoms of the property</h2><ul id="atoms"></ul></section>
  <section id="events-section"><h2>Events</h2><ul id="events"></ul></section>
  <section id="intentions-section"><h2>Intentions</h2><ul id="intentions"></ul></section>
  <section id="beliefs-section"><h2>Beliefs that change <span class="note">(green: added by this step, struck out: removed)</span></h2><ul id="beliefs"></ul></section>
</div>
<details id="static-facts"><summary id="static-summary">Static facts</summary><ul id="static"></ul></details>
<p id="ending"></p>
<p class="note">Keys: &larr; &rarr; step, Home / End the first and last step, V the violation.</p>
<script type="application/json" id="trace">__TRACE__</script>
<script>
"use strict";
const trace = JSON.parse(document.getElementById("trace").textContent);
const steps = trace.steps;
const loop = trace.loop_start;
const allAtoms = trace.property_atoms || [];
const slider = document.getElementById("slider");
const last = Math.max(0, steps.length - 1);
slider.max = String(last);
document.getElementById("step-count").textContent = String(last);
document.getElementById("title").textContent =
  (trace.property ? trace.property + " — " : "") + trace.target + (trace.scenario ? ", scenario " + trace.scenario : "");
document.getElementById("says").textContent = trace.says || "";
document.getElementById("formula").textContent = trace.formula || "";
document.getElementById("verdict").textContent = trace.result ? trace.result.verdict : trace.kind;
document.getElementById("ending").textContent =
  loop === null || loop === undefined ? "" : "After the last step the run goes back to step " + loop + " and repeats forever.";

// where the property fails: the last step of a path, the loop's first step of a lasso
const isLoop = loop !== null && loop !== undefined;
const violation = trace.kind === "counterexample" && steps.length ? (isLoop ? loop : last) : null;

const minds = steps.map(s => s.mind || {beliefs: [], events: [], intentions: []});
// beliefs held at every step: the static facts (the map...), listed apart
const staticFacts = new Set(minds.length ? minds[0].beliefs : []);
for (const m of minds) {
  const here = new Set(m.beliefs);
  for (const b of Array.from(staticFacts)) if (!here.has(b)) staticFacts.delete(b);
}
{
  const facts = Array.from(staticFacts).sort();
  const ul = document.getElementById("static");
  for (const f of facts) { const li = document.createElement("li"); li.textContent = f; ul.append(li); }
  document.getElementById("static-summary").textContent =
    "Static facts: " + facts.length + " belief" + (facts.length === 1 ? "" : "s") + " held at every step of this trace";
}
{
  const legend = trace.legend || {};
  const ul = document.getElementById("legend");
  for (const [mark, meaning] of Object.entries(legend)) {
    const li = document.createElement("li");
    const code = document.createElement("code");
    code.textContent = mark;
    li.append(code, " " + meaning);
    ul.append(li);
  }
}

function label(s, i) {
  const parts = [];
  if (i === violation) parts.push(isLoop ? "the loop (violation)" : "violation");
  else if (isLoop && i === loop) parts.push("the loop starts");
  if (s.category === "safety" && s.event) parts.push("safety " + s.event.replace(/\[source\([a-z]+\)\]$/, ""));
  for (const a of s.actions || []) parts.push(a);
  if ((s.failures || []).length) parts.push("failure");
  return parts.join(", ");
}
const jumps = document.getElementById("jumps");
const jumpButtons = [];
steps.forEach((s, i) => {
  const text = label(s, i);
  if (!text) return;
  const b = document.createElement("button");
  b.className = "jump" + (i === violation ? " violation" : "") + (s.category === "safety" ? " safety" : "");
  b.dataset.step = String(i);
  b.textContent = i + ": " + text;
  b.addEventListener("click", () => show(i));
  jumps.append(b);
  jumpButtons.push(b);
});

function list(id, items, mark) {
  const ul = document.getElementById(id);
  ul.replaceChildren();
  items.forEach((item, k) => {
    const li = document.createElement("li");
    if (typeof item === "string") { li.textContent = item; } else { li.append(item); }
    const m = mark ? mark(item, k) : "";
    if (m) li.className = m;
    ul.append(li);
  });
  if (items.length === 0) {
    const li = document.createElement("li");
    li.textContent = "(none)";
    li.className = "false";
    ul.append(li);
  }
}

function detail(dl, term, text) {
  if (text === null || text === undefined || text === "" || (Array.isArray(text) && text.length === 0)) return;
  const dt = document.createElement("dt");
  dt.textContent = term;
  const dd = document.createElement("dd");
  dd.textContent = Array.isArray(text) ? text.join(", ") : String(text);
  dl.append(dt, dd);
}

function intentionText(it) {
  return "intention " + it.id + (it.atomic ? " (atomic)" : "") + ": " +
    it.stack.map(im => im.trigger + (im.next ? " → " + (im.next_bound || im.next) : "")).join("  |  ");
}

function changed(id, yes) { document.getElementById(id).classList.toggle("changed", yes); }

function show(i) {
  i = Math.max(0, Math.min(last, i));
  const s = steps[i];
  if (!s) return;
  const before = i > 0 ? steps[i - 1] : null;
  slider.value = String(i);
  document.getElementById("step-number").textContent = String(i);
  const mark = document.getElementById("loop-mark");
  mark.replaceChildren();
  if (i === loop || i === violation) {
    const span = document.createElement("span");
    span.className = "loop";
    span.textContent = i === violation ? (isLoop ? "the loop starts here: the property fails on it" : "the property fails here") : "the loop starts here";
    mark.append(span);
  }
  for (const b of jumpButtons) b.classList.toggle("current", b.dataset.step === String(i));
  const dl = document.getElementById("details");
  dl.replaceChildren();
  detail(dl, "environment", i === 0 ? "initial state" : s.environment);
  const bare = p => p.replace(/\[source\(percept\)\]$/, "");
  detail(dl, "perceives", s.percepts_added.map(p => "+" + bare(p)).concat(s.percepts_removed.map(p => "-" + bare(p))));
  detail(dl, "receives", (s.messages_received || []).map(m => m.performative + " " + m.content + " from " + m.from));
  detail(dl, "event", s.event ? s.event + (s.category ? " [" + s.category + "]" : "") : null);
  const unifier = s.unifier ? Object.entries(s.unifier).map(([k, v]) => k + "=" + v).join(", ") : "";
  detail(dl, "plan", s.plan ? s.plan.label + " (" + s.plan.location + ")" + (unifier ? " with " + unifier : "") : null);
  const formula = s.formula_bound || s.formula;
  detail(dl, "intention", s.intention !== null && s.intention !== undefined && formula ? s.intention + ": " + formula : null);
  detail(dl, "actions", s.actions);
  const own = b => !/\[source\(percept\)\]$/.test(b);
  detail(dl, "believes", s.beliefs_added.filter(own));
  detail(dl, "forgets", s.beliefs_removed.filter(own));
  detail(dl, "failures", s.failures.map(f => f.message + (f.dropped ? " (intention dropped)" : "")));
  const world = s.world || s.world_summary || "";
  document.getElementById("world").textContent = world;
  changed("world-section", before !== null && world !== (before.world || before.world_summary || ""));
  const holding = new Set(s.atoms || []);
  const names = allAtoms.length ? allAtoms : Array.from(holding);
  list("atoms", names.map(a => {
    const span = document.createElement("span");
    const on = holding.has(a);
    span.className = on ? "true" : "false";
    span.dataset.atom = a;
    span.dataset.holds = String(on);
    span.textContent = a + (on ? "  true" : "  false");
    return span;
  }));
  const mind = minds[i];
  const prev = before !== null ? minds[i - 1] : null;
  const prevEvents = new Set(prev ? prev.events : []);
  list("events", mind.events, e => prev && !prevEvents.has(e) ? "added" : "");
  changed("events-section", prev !== null && mind.events.join("\n") !== prev.events.join("\n"));
  const prevTexts = prev ? prev.intentions.map(intentionText) : [];
  const prevIntentions = new Set(prevTexts);
  const texts = mind.intentions.map(intentionText);
  list("intentions", texts, t => prev && !prevIntentions.has(t) ? "changed" : "");
  changed("intentions-section", prev !== null && texts.join("\n") !== prevTexts.join("\n"));
  const held = new Set(mind.beliefs);
  const beliefs = mind.beliefs.filter(b => !staticFacts.has(b));
  const gone = prev ? prev.beliefs.filter(b => !held.has(b) && !staticFacts.has(b)) : [];
  const prevBeliefs = new Set(prev ? prev.beliefs : []);
  list("beliefs", beliefs.concat(gone), (b, k) => k >= beliefs.length ? "removed" : (prev && !prevBeliefs.has(b) ? "added" : ""));
  changed("beliefs-section", prev !== null && (gone.length > 0 || beliefs.some(b => !prevBeliefs.has(b))));
}

slider.addEventListener("input", () => show(Number(slider.value)));
document.getElementById("prev").addEventListener("click", () => show(Number(slider.value) - 1));
document.getElementById("next").addEventListener("click", () => show(Number(slider.value) + 1));
document.addEventListener("keydown", e => {
  if (e.target === slider && (e.key === "ArrowLeft" || e.key === "ArrowRight")) return;  // the slider moves itself
  if (e.key === "ArrowLeft") show(Number(slider.value) - 1);
  else if (e.key === "ArrowRight") show(Number(slider.value) + 1);
  else if (e.key === "Home") show(0);
  else if (e.key === "End") show(last);
  else if ((e.key === "v" || e.key === "V") && violation !== null) show(violation);
});
// opens at the violation (a step given as #N in the address wins)
const asked = /^#(\d+)$/.exec(location.hash);
show(asked ? Number(asked[1]) : (violation !== null ? violation : 0));
</script>
</body>
</html>
"""


# Inside <script>, the HTML parser reacts to "</script", "<!--" and "<script" whatever the
# JavaScript says, and U+2028/U+2029 end a line in older JavaScript: in the embedded JSON these
# characters are written as \u escapes (the same string for JSON.parse and for JavaScript).
_SCRIPT_SAFE = str.maketrans({c: f"\\u{ord(c):04x}" for c in ("<", ">", "&", "\u2028", "\u2029")})


def viewer(doc: dict[str, Any]) -> str:
    """The viewer page for a trace document."""
    title = f"{doc.get('property') or doc.get('kind', 'trace')}: {doc.get('target', '')}"
    data = json.dumps(doc).translate(_SCRIPT_SAFE)
    return _PAGE.replace("__TITLE__", html.escape(title)).replace("__TRACE__", data)


def write_viewer(path: str | Path, doc: dict[str, Any]) -> None:
    """Write the viewer of ``doc`` to ``path``."""
    Path(path).write_text(viewer(doc), encoding="utf-8")

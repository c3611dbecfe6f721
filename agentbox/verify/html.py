"""A self-contained HTML viewer of a trace: one file, no network resources.

A slider (and the arrow keys) steps through the trace; each step shows what the environment
did, what the agent perceived, the event it selected and its category, the plan, the intention
and its action, the belief changes, the world drawn, the agent's mind (beliefs, events,
intentions) and which atoms of the property hold. The trace is embedded as JSON.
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
  body { font-family: system-ui, sans-serif; margin: 1.5em; color: #222; max-width: 70em; }
  h1 { font-size: 1.3em; margin-bottom: 0.2em; }
  .says { margin-top: 0; color: #444; }
  code, pre { font-family: ui-monospace, Menlo, Consolas, monospace; }
  .formula { background: #f4f4f4; padding: 0.3em 0.6em; display: inline-block; }
  .controls { margin: 1em 0; display: flex; align-items: center; gap: 0.8em; }
  #slider { flex: 1; }
  .grid { display: grid; grid-template-columns: 1fr 1fr; gap: 1em; }
  section { border: 1px solid #ddd; border-radius: 4px; padding: 0.6em 0.9em; }
  section h2 { font-size: 1em; margin: 0 0 0.4em 0; color: #555; }
  #world { font-size: 1.2em; line-height: 1.3; margin: 0; }
  ul { margin: 0; padding-left: 1.2em; max-height: 18em; overflow-y: auto; }
  .true { color: #0a6d0a; font-weight: bold; }
  .false { color: #999; }
  .loop { background: #fff3c4; padding: 0.1em 0.4em; border-radius: 3px; }
  .verdict { font-weight: bold; color: #b00020; }
  dt { font-weight: bold; float: left; width: 7em; clear: left; }
  dd { margin-left: 7.5em; margin-bottom: 0.2em; }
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
<div class="grid">
  <section><h2>This step</h2><dl id="details"></dl></section>
  <section><h2>The world</h2><pre id="world"></pre></section>
  <section><h2>Atoms of the property</h2><ul id="atoms"></ul></section>
  <section><h2>Events</h2><ul id="events"></ul></section>
  <section><h2>Intentions</h2><ul id="intentions"></ul></section>
  <section><h2>Beliefs</h2><ul id="beliefs"></ul></section>
</div>
<p id="ending"></p>
<script type="application/json" id="trace">__TRACE__</script>
<script>
"use strict";
const trace = JSON.parse(document.getElementById("trace").textContent);
const steps = trace.steps;
const loop = trace.loop_start;
const allAtoms = trace.property_atoms || [];
const slider = document.getElementById("slider");
slider.max = String(steps.length - 1);
document.getElementById("step-count").textContent = String(steps.length - 1);
document.getElementById("title").textContent =
  (trace.property ? trace.property + " — " : "") + trace.target + (trace.scenario ? ", scenario " + trace.scenario : "");
document.getElementById("says").textContent = trace.says || "";
document.getElementById("formula").textContent = trace.formula || "";
document.getElementById("verdict").textContent = trace.result ? trace.result.verdict : trace.kind;
document.getElementById("ending").textContent =
  loop === null || loop === undefined ? "" : "After the last step the run goes back to step " + loop + " and repeats forever.";

function list(id, items) {
  const ul = document.getElementById(id);
  ul.replaceChildren();
  for (const item of items) {
    const li = document.createElement("li");
    if (typeof item === "string") { li.textContent = item; } else { li.append(item); }
    ul.append(li);
  }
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

function show(i) {
  const s = steps[i];
  slider.value = String(i);
  document.getElementById("step-number").textContent = String(i);
  document.getElementById("loop-mark").innerHTML = i === loop ? '<span class="loop">the loop starts here</span>' : "";
  const dl = document.getElementById("details");
  dl.replaceChildren();
  detail(dl, "environment", i === 0 ? "initial state" : s.environment);
  const bare = p => p.replace(/\[source\(percept\)\]$/, "");
  detail(dl, "perceives", s.percepts_added.map(p => "+" + bare(p)).concat(s.percepts_removed.map(p => "-" + bare(p))));
  detail(dl, "event", s.event ? s.event + (s.category ? " [" + s.category + "]" : "") : null);
  detail(dl, "plan", s.plan ? s.plan.label + " (" + s.plan.location + ")" : null);
  detail(dl, "intention", s.intention !== null && s.intention !== undefined && s.formula ? s.intention + ": " + s.formula : null);
  detail(dl, "actions", s.actions);
  detail(dl, "believes", s.beliefs_added);
  detail(dl, "forgets", s.beliefs_removed);
  detail(dl, "failures", s.failures.map(f => f.message + (f.dropped ? " (intention dropped)" : "")));
  document.getElementById("world").textContent = s.world || s.world_summary || "";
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
  const mind = s.mind || {beliefs: [], events: [], intentions: []};
  list("events", mind.events);
  list("intentions", mind.intentions.map(it =>
    "intention " + it.id + (it.atomic ? " (atomic)" : "") + ": " + it.stack.map(im => im.trigger + (im.next ? " → " + im.next : "")).join("  |  ")));
  list("beliefs", mind.beliefs);
}

slider.addEventListener("input", () => show(Number(slider.value)));
document.getElementById("prev").addEventListener("click", () => show(Math.max(0, Number(slider.value) - 1)));
document.getElementById("next").addEventListener("click", () => show(Math.min(steps.length - 1, Number(slider.value) + 1)));
document.addEventListener("keydown", e => {
  if (e.key === "ArrowLeft") show(Math.max(0, Number(slider.value) - 1));
  if (e.key === "ArrowRight") show(Math.min(steps.length - 1, Number(slider.value) + 1));
});
show(0);
</script>
</body>
</html>
"""


def viewer(doc: dict[str, Any]) -> str:
    """The viewer page for a trace document."""
    title = f"{doc.get('property') or doc.get('kind', 'trace')}: {doc.get('target', '')}"
    data = json.dumps(doc).replace("</", "<\\/")  # never end the script element early
    return _PAGE.replace("__TITLE__", html.escape(title)).replace("__TRACE__", data)


def write_viewer(path: str | Path, doc: dict[str, Any]) -> None:
    """Write the viewer of ``doc`` to ``path``."""
    Path(path).write_text(viewer(doc), encoding="utf-8")

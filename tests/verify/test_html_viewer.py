"""The counterexample viewer in a real browser: headless Chromium, driven over WebDriver,
opens at the violation, steps by keys, slider and jump list, highlights what changed and
lists the static facts apart."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest

from agentbox.verify.commands import check_command

from .webdriver import Browser, chromium_binaries

ROOT = Path(__file__).resolve().parents[2]
BINARIES = chromium_binaries()
pytestmark = pytest.mark.skipif(
    BINARIES is None,
    reason="needs the Debian packages chromium and chromium-driver (make test installs them)",
)


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    assert BINARIES is not None
    b = Browser(*BINARIES)
    try:
        yield b
    finally:
        b.close()


@pytest.fixture(scope="module")
def viewer(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The viewer of a collision found with Jason's default selection."""
    out = tmp_path_factory.mktemp("viewer") / "collision.html"
    status = check_command(
        str(ROOT / "models" / "grid"),
        scenario="paper",
        properties=["no-collision"],
        selection="jason",
        html_file=str(out),
        progress=False,
        out=open("/dev/null", "w"),  # noqa: SIM115
        err=open("/dev/null", "w"),  # noqa: SIM115
    )
    assert status == 1
    return out


def atoms_shown(browser: Browser) -> dict[str, str | None]:
    return {
        str(browser.attribute(e, "data-atom")): browser.attribute(e, "data-holds")
        for e in browser.find_all("#atoms span")
    }


HOME, END, LEFT, RIGHT = "\ue011", "\ue010", "\ue012", "\ue014"


def test_the_viewer_opens_at_the_violation(browser: Browser, viewer: Path) -> None:
    browser.open(viewer.as_uri())
    last = browser.text(browser.find("#step-count"))
    assert browser.text(browser.find("#step-number")) == last
    assert browser.text(browser.find("#loop-mark")) == "the property fails here"
    assert atoms_shown(browser) == {"collision": "true"}
    assert "with Next=b, Current=a, Direction=right" in browser.text(browser.find("#details"))


def test_home_goes_to_the_initial_state(browser: Browser, viewer: Path) -> None:
    browser.open(viewer.as_uri())
    browser.keys(browser.find("body"), HOME)
    assert browser.text(browser.find("#step-number")) == "0"
    assert browser.text(browser.find("#title")).startswith("no-collision")
    world = browser.text(browser.find("#world"))
    assert "Ra" in world and "?c" in world  # the robot at a, the obstacle its map misses
    assert atoms_shown(browser) == {"collision": "false"}
    details = browser.text(browser.find("#details"))
    assert "initial state" in details


def test_stepping_to_the_end_shows_the_collision(browser: Browser, viewer: Path) -> None:
    browser.open(viewer.as_uri())
    browser.keys(browser.find("body"), HOME)
    last = int(browser.text(browser.find("#step-count")))
    assert last > 3
    following = browser.find("#next")
    for _ in range(last + 2):  # clicking past the end stays on the last step
        browser.click(following)
    assert browser.text(browser.find("#step-number")) == str(last)
    assert atoms_shown(browser) == {"collision": "true"}
    details = browser.text(browser.find("#details"))
    assert "move(right)" in details and "+!waypoint(b)" in details
    assert "Pb" in browser.text(browser.find("#world"))  # the pedestrian the robot ran into
    intentions = browser.text(browser.find("#intentions"))
    assert "+!waypoint(b)" in intentions
    # the intended means with their bindings, as the run has them
    assert "+!waypoint(b)[source(self)] → move(right)" in intentions
    assert "→ !waypoint(b)" in intentions and "→ !navigate(d)" in intentions
    assert "Direction)" not in intentions and "Next)" not in intentions


def test_the_arrow_keys_and_slider_move_between_steps(browser: Browser, viewer: Path) -> None:
    browser.open(viewer.as_uri())
    slider = browser.find("#slider")
    browser.keys(browser.find("body"), HOME + RIGHT + RIGHT)
    assert browser.text(browser.find("#step-number")) == "2"
    browser.keys(browser.find("body"), LEFT)
    assert browser.text(browser.find("#step-number")) == "1"
    assert browser.property(slider, "value") == "1"
    browser.keys(slider, RIGHT)  # the slider itself, moved from the keyboard: one step
    assert browser.text(browser.find("#step-number")) == "2"
    browser.keys(browser.find("body"), END)
    last = browser.text(browser.find("#step-count"))
    assert browser.property(slider, "value") == last
    browser.keys(browser.find("body"), HOME + "v")  # V: back to the violation
    assert browser.text(browser.find("#step-number")) == last


def test_the_jump_list_goes_to_the_key_steps(browser: Browser, viewer: Path) -> None:
    browser.open(viewer.as_uri())
    browser.keys(browser.find("body"), HOME)
    jumps = browser.find_all("#jumps button")
    texts = [browser.text(j) for j in jumps]
    last = browser.text(browser.find("#step-count"))
    assert texts == [f"{last}: violation, move(right)"]
    browser.click(jumps[0])
    assert browser.text(browser.find("#step-number")) == last


def test_what_changed_is_highlighted_and_static_facts_are_apart(
    browser: Browser, viewer: Path
) -> None:
    browser.open(viewer.as_uri())
    added = [browser.text(e) for e in browser.find_all("#beliefs li.added")]
    assert added == ["pedestrian(right)[source(percept)]"]  # perceived in the last step
    assert "changed" in str(browser.attribute(browser.find("#world-section"), "class"))
    beliefs = [browser.text(e) for e in browser.find_all("#beliefs li")]
    assert not any(b.startswith("possible(") for b in beliefs)  # the map: static
    summary = browser.text(browser.find("#static-summary"))
    assert summary.startswith("Static facts: ") and "held at every step" in summary
    statics = [browser.property(e, "textContent") for e in browser.find_all("#static li")]
    assert "possible(a,b)[source(self)]" in statics
    browser.keys(browser.find("body"), LEFT)  # step 8 left the world as step 7 had it
    assert "changed" not in str(browser.attribute(browser.find("#world-section"), "class"))
    legend = browser.text(browser.find("#legend"))
    assert "R the robot" in legend and "P a pedestrian" in legend


def test_a_lasso_opens_at_the_start_of_its_loop(browser: Browser, tmp_path: Path) -> None:
    out = tmp_path / "mission.html"
    with open(os.devnull, "w") as null:
        status = check_command(
            str(ROOT / "models" / "grid"),
            scenario="paper",
            properties=["mission-completes"],
            selection="jason",
            html_file=str(out),
            progress=False,
            out=null,
            err=null,
        )
    assert status == 1
    browser.open(out.as_uri())
    step = browser.text(browser.find("#step-number"))
    assert "the loop starts here" in browser.text(browser.find("#loop-mark"))
    ending = browser.text(browser.find("#ending"))
    assert ending == f"After the last step the run goes back to step {step} and repeats forever."
    safety = [browser.text(b) for b in browser.find_all("#jumps button.safety")]
    assert any("safety +pedestrian(down)" in t for t in safety)
    browser.open("about:blank")
    browser.open(out.as_uri() + "#3")  # a step in the address wins
    assert browser.text(browser.find("#step-number")) == "3"

"""The counterexample viewer in a real browser: headless Chromium, driven over WebDriver,
shows the first and the last step of a counterexample."""

from __future__ import annotations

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


def test_the_viewer_opens_on_the_initial_state(browser: Browser, viewer: Path) -> None:
    browser.open(viewer.as_uri())
    assert browser.text(browser.find("#step-number")) == "0"
    assert browser.text(browser.find("#title")).startswith("no-collision")
    world = browser.text(browser.find("#world"))
    assert "Ra" in world and "?c" in world  # the robot at a, the obstacle its map misses
    assert atoms_shown(browser) == {"collision": "false"}
    details = browser.text(browser.find("#details"))
    assert "initial state" in details


def test_stepping_to_the_end_shows_the_collision(browser: Browser, viewer: Path) -> None:
    browser.open(viewer.as_uri())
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


def test_the_arrow_keys_and_slider_move_between_steps(browser: Browser, viewer: Path) -> None:
    browser.open(viewer.as_uri())
    slider = browser.find("#slider")
    browser.keys(browser.find("body"), "\ue014\ue014")  # ArrowRight twice
    assert browser.text(browser.find("#step-number")) == "2"
    browser.keys(browser.find("body"), "\ue012")  # ArrowLeft
    assert browser.text(browser.find("#step-number")) == "1"
    assert browser.property(slider, "value") == "1"

"""The default terminal, 80x24, read off the screen as drawn (issue 13 item 1 leftovers):
a stale reason in full in the message line and a short results title, calculator titles
whole, the tables without a sideways scrollbar and every number reachable."""

from __future__ import annotations

from textual.widgets import Select

from lowthrust_tui.app import LowThrustApp
from lowthrust_tui.session import MissionSession

from .harness import SATURN, cell_text, pilot_test, settle

SMALL = (80, 24)


def screen_lines(app) -> list[str]:
    """The screen as drawn, one string per row."""
    return ["".join(seg.text for seg in strip)
            for strip in app.screen._compositor.render_strips()]


def rows_of(app, widget) -> str:
    """The text drawn in ``widget``'s region, its rows joined by spaces."""
    region = widget.region
    lines = screen_lines(app)[region.y:region.bottom]
    return " ".join(filter(None, (line[region.x:region.right].strip() for line in lines)))


@pilot_test
async def test_a_long_stale_reason_is_in_full_in_the_message_line_and_the_title_is_short():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SMALL) as pilot:
        await settle(pilot)
        for widget_id, value in (("mission-target", "uranus"),
                                 ("mission-heliocentric", "rendezvous"),
                                 ("heliocentric-source", "table")):
            app.screen.query_one(f"#{widget_id}", Select).value = value
            await settle(pilot)
        why = app.session.stale_why()
        assert app.stale and len(why) > 2 * 78  # longer than two rows
        assert why.startswith("Heliocentric J source: Table IV-1 has no Uranus rendezvous")
        # the title names the field, whole, within the panel
        title = app.screen.query_one("#results-status")
        assert cell_text(app, "results-status") == "Results STALE: Heliocentric J source"
        assert rows_of(app, title) == "Results STALE: Heliocentric J source"
        # the message line wraps to show every word of the reason
        line = app.screen.query_one("#message-line")
        assert line.has_class("-error") and line.region.height == 3
        drawn = rows_of(app, line)
        assert "…" not in drawn
        assert " ".join(drawn.split()) == "✗ " + " ".join(why.split())
        # fixed: one row again, the title plain
        app.screen.query_one("#heliocentric-source", Select).value = "auto"
        await settle(pilot)
        assert not app.stale
        assert line.region.height == 1 and cell_text(app, "results-status") == "Results"


def test_a_stale_title_names_the_label_else_the_symbol_else_nothing():
    session = MissionSession()
    session.invalid = {"powerplant.specific_mass_kg_per_kw": "out of range"}
    assert session.stale_name(25) == "Powerplant specific mass"
    assert session.stale_name(20) == "α_w"
    session.invalid["mission.duration_days"] = "must be a number"
    assert session.stale_name(25) == "α_w (+1)"
    session.invalid = {"thruster.efficiency_table_C_km_s": "bad"}
    assert session.stale_name(25) == "C_i"
    session.invalid = {"mission.name": "too long"}
    assert session.stale_name(4) == ""  # the title then says "see the message line"
    session.invalid = {}
    assert session.stale_name(25) == ""

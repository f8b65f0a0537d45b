"""The HTML report, a folder of static pages (inline CSS and SVG; math as MathML), from a JSON report.

    from harness.report import write_html
    write_html("reports/html", report)  # index.html, claims.js (the search index), problems/<stem>.html

It works offline, from file:// too: the index loads only its claims.js beside it, nothing from the network.
"""

from harness.report.github import annotations
from harness.report.html import render_html, write_html

__all__ = ["annotations", "render_html", "write_html"]

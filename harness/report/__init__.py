"""The HTML report: one self-contained page (inline CSS, JS and SVG; math as MathML) from a JSON report.

    from harness.report import write_html
    write_html("reports/html", report)          # writes reports/html/index.html

The page works offline: it loads nothing, from the network or from disk.
"""

from harness.report.github import annotations
from harness.report.html import render_html, write_html

__all__ = ["annotations", "render_html", "write_html"]

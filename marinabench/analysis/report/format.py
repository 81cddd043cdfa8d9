"""Numbers and tables as the report writes them: rounding, intervals, p-values, Markdown and LaTeX
tables, and the writer that collects report.md and its files."""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from marinabench.core.io import atomic_write_bytes

METRIC_SHORT = {"rmse_m": "non-lost RMSE", "lost_pct": "lost-track percentage",
                "duration_s": "continuous non-lost duration", "interruptions": "interruptions"}
"""Metric → name inside a sentence."""


METRIC_INFO = {
    "rmse_m": ("Non-lost RMSE", "m", 1),
    "lost_pct": ("Lost track", "%", 1),
    "duration_s": ("Continuous non-lost duration", "s", 1),
    "interruptions": ("Interruptions per episode", "", 2),
}
"""Metric → (name, unit, decimals) used in tables and text."""


DELTA_UNIT = {"rmse_m": "m", "lost_pct": "pp", "duration_s": "s", "interruptions": ""}
"""Unit of a paired difference (lost-track differences are percentage points)."""


EXTRA_METRICS = {
    "lost_pct_after_bootstrap": ("Lost track after the initial bootstrap", "%", 1),
    "rmse_dlost_m": ("Non-lost RMSE, fully lost visits at d_lost", "m", 1),
    "duration_dlost_s": ("Continuous non-lost duration, fully lost visits at 0 s", "s", 1),
}
"""Sensitivity metrics of every episode × zone, beside the paper's four (SPEC §9)."""


BOOT_MARK = "†"
"""Marks an interval that is a percentile bootstrap (small n, or a t-interval leaving the range)."""


FLAG_CODES = {"primary": "T", "family": "F", "fully_lost": "L", "after_bootstrap": "B"}
"""Code of each alternative analysis in a table's Flags column."""


KIND_LABEL = {"difference": "difference", "equivalence": "equivalence (TOST)",
              "non-inferiority": "non-inferiority"}


def num(x, digits: int = 1) -> str:
    """``x`` with ``digits`` decimals; "–" for None or not finite.

    A negative value keeps its minus sign at every precision (−0.004 → "-0.00" with two
    decimals): a difference that rounds to zero still says on which side it lies. Zero (and
    −0.0) prints without a sign.
    """
    if x is None or not np.isfinite(float(x)):
        return "–"
    x = float(x)
    text = f"{abs(x):.{digits}f}"
    return "-" + text if x < 0 else text


def signed_num(x, digits: int = 2) -> str:
    """``x`` with its sign and ``digits`` decimals ("+0.00" for a small positive value, "-0.00" for a
    small negative one, "0.00" for zero); "–" for None or not finite."""
    if x is None or not np.isfinite(float(x)):
        return "–"
    x = float(x)
    text = f"{abs(x):.{digits}f}"
    return ("+" if x > 0 else "-" if x < 0 else "") + text


def ci_text(mean, lo, hi, digits: int = 1, signed: bool = False, nonneg: bool = False) -> str:
    """``mean [lo, hi]``; ``nonneg``: the quantity cannot be negative, bounds shown clipped at 0."""
    f = signed_num if signed else num
    if not (np.isfinite(lo) and np.isfinite(hi)):
        return f(mean, digits)
    if nonneg:
        lo, hi = max(lo, 0.0), max(hi, 0.0)
    return f"{f(mean, digits)} [{f(lo, digits)}, {f(hi, digits)}]"


def p_text(p) -> str:
    """A p-value in a table: three decimals, "< 0.001" below that, "–" when missing."""
    if p is None or not np.isfinite(p):
        return "–"
    return "< 0.001" if p < 0.001 else f"{p:.3f}"


def p_is(p, name: str = "p") -> str:
    """``p = 0.018`` / ``p < 0.001`` inside a sentence."""
    text = p_text(p)
    return f"{name} {text}" if text.startswith("<") else f"{name} = {text}"


def dz_text(x) -> str:
    """Cohen's d_z; ±∞ for a constant non-zero difference."""
    if x is not None and np.isinf(float(x)):
        return "+∞" if x > 0 else "−∞"
    return signed_num(x, 2)


def flops_text(x: float) -> str:
    """A FLOP count: three significant digits, in e-notation from 1000 (``1.234e6``)."""
    return f"{x:.3g}" if x < 1e3 else f"{x:.3e}".replace("e+0", "e").replace("e+", "e")


def unit_suffix(metric: str) -> str:
    """The unit of a paired difference of ``metric`` after a number (" m", " pp"), or ""."""
    u = DELTA_UNIT.get(metric, "")
    return f" {u}" if u else ""


def metric_name(metric: str) -> str:
    """The display name of a metric (:data:`METRIC_INFO`, :data:`EXTRA_METRICS`), else the column name."""
    return (METRIC_INFO.get(metric) or EXTRA_METRICS.get(metric) or (metric,))[0]


def zone_label(z, zone_names: Mapping) -> str:
    """"Zone 2 (entrance)", or "Zone 2" for a zone without a name."""
    name = zone_names.get(int(z))
    return f"Zone {int(z)} ({name})" if name else f"Zone {int(z)}"


def md_table(df: pd.DataFrame) -> str:
    """A Markdown table of ``df`` (cells as text, ``|`` escaped)."""
    cols = [str(c) for c in df.columns]
    esc = [[str(v).replace("|", "\\|") for v in row] for row in df.itertuples(index=False)]
    lines = ["| " + " | ".join(cols) + " |", "|" + "|".join(" --- " for _ in cols) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in esc]
    return "\n".join(lines)


_TEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
                "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}",
                "^": r"\textasciicircum{}"}


_TEX_UNICODE = {"Δ": r"$\Delta$", "µ": r"$\mu$", "μ": r"$\mu$", "−": "$-$", "×": r"$\times$",
                "±": r"$\pm$", "Σ": r"$\Sigma$", "→": r"$\rightarrow$", "≤": r"$\leq$",
                "≥": r"$\geq$", "–": "--", "²": r"$^2$", "p̂": r"$\hat{p}$", "·": r"$\cdot$",
                "≈": r"$\approx$", "<": r"$<$", ">": r"$>$", "✓": "yes", "✗": "no",
                "∞": r"$\infty$", "†": r"$^{\dagger}$", "√": r"$\surd$", "◆": r"$\blacklozenge$",
                "α": r"$\alpha$", "π": r"$\pi$", "σ": r"$\sigma$", "§": r"\S{}"}


def _tex_escape(s: str) -> str:
    """``s`` for LaTeX: special characters escaped, the report's Unicode symbols as math."""
    out = "".join(_TEX_SPECIAL.get(ch, ch) for ch in str(s))
    for k, v in _TEX_UNICODE.items():
        out = out.replace(k, v)
    return re.sub(r"(?<![\w$])-(?=\d)", "$-$", out)  # a minus sign, not a hyphen


def _is_numeric_cell(v) -> bool:
    """Whether a cell reads as a number (for right alignment)."""
    v = str(v).strip()
    return not v or v[0] in "0123456789+-−–<"


def tex_table(df: pd.DataFrame, caption: str, label: str) -> str:
    """A booktabs table: numeric columns right-aligned, text columns left-aligned."""
    align = "".join("r" if df[c].map(_is_numeric_cell).all() else "l" for c in df.columns)
    lines = [
        "% generated by marinabench.report; needs \\usepackage{booktabs}",
        "\\begin{table}[t]",
        "  \\centering",
        "  \\small",
        f"  \\caption{{{_tex_escape(caption)}}}",
        f"  \\label{{tab:{label}}}",
        f"  \\begin{{tabular}}{{{align}}}",
        "    \\toprule",
        "    " + " & ".join(_tex_escape(c) for c in df.columns) + " \\\\",
        "    \\midrule",
    ]
    lines += ["    " + " & ".join(_tex_escape(v) for v in row) + " \\\\"
              for row in df.itertuples(index=False)]
    lines += ["    \\bottomrule", "  \\end{tabular}", "\\end{table}", ""]
    return "\n".join(lines)


class Writer:
    """Collects the report's Markdown and writes its tables and figures into a staging folder."""

    def __init__(self, folder: Path):
        self.folder = folder
        self.md: list[str] = []
        self.files: list[str] = []

    def text(self, *lines: str) -> None:
        """Append Markdown lines and a blank line."""
        self.md.extend(lines)
        self.md.append("")

    def csv(self, name: str, df: pd.DataFrame) -> None:
        """Write ``name.csv`` (full precision, no index)."""
        atomic_write_bytes(self.folder / f"{name}.csv", df.to_csv(index=False).encode())
        self.files.append(f"{name}.csv")

    def table(self, name: str, display: pd.DataFrame, caption: str) -> None:
        """A Markdown table in the report and the same table as ``name.tex``."""
        self.text(f"*Table: {caption}* (`{name}.tex`)", "", md_table(display))
        atomic_write_bytes(self.folder / f"{name}.tex", tex_table(display, caption, name).encode())
        self.files.append(f"{name}.tex")

    def figure(self, name: str, caption: str) -> None:
        """Reference ``name`` (already written) as a figure of report.md."""
        self.files.append(name)
        self.text(f"![{caption}]({name})", "", f"*Figure: {caption}*")

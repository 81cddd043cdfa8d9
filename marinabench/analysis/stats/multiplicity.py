"""Multiple comparisons: Holm's step-down adjustment of a family of p-values.

Holm's procedure (``statsmodels.stats.multitest.multipletests(method="holm")``) controls the
familywise error rate at α for any dependence between the tests. Note that the statsmodels
function's *default* method is Holm–Šidák, which is not what the paper reports. Which tests form
a family is a decision of :mod:`marinabench.analysis.stats.decisions`.
"""

from __future__ import annotations

import gc

import numpy as np
from statsmodels.stats.multitest import multipletests

__all__ = ["holm"]


def holm(pvalues) -> np.ndarray:
    """Holm step-down adjusted p-values, NaN-aware.

    With the m non-NaN p-values sorted, ``p_(1) ≤ … ≤ p_(m)``, the adjusted value of the i-th is
    ``p̃_(i) = max_{j ≤ i} min(1, (m − j + 1) · p_(j))``; rejecting where ``p̃ < α`` is Holm's
    step-down test at familywise level α.

    Parameters
    ----------
    pvalues : array_like, shape ``(m,)``
        Raw p-values of one family; NaN entries are excluded from the family and stay NaN.

    Returns
    -------
    ndarray, shape ``(m,)``
        Adjusted p-values in the input order.
    """
    p = np.asarray(pvalues, dtype=float).ravel()
    out = np.full(p.shape, np.nan)
    ok = ~np.isnan(p)
    if ok.any():
        # statsmodels' Holm branch calls gc.collect(), which walks every live object: with a
        # report's step log in memory that is ~0.1 s per family. Frozen objects are skipped.
        # (Objects a caller froze itself stay frozen: then nothing is frozen or unfrozen here.)
        ours = gc.get_freeze_count() == 0
        if ours:
            gc.freeze()
        try:
            out[ok] = multipletests(p[ok], method="holm")[1]
        finally:
            if ours:
                gc.unfreeze()
    return out

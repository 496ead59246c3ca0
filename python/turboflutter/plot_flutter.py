"""Deprecated: the p-k flutter plots are in :mod:`turboflutter.plot`.

``turboflutter.plot_flutter`` is kept as an alias of :func:`turboflutter.plot.damping_ratio_vs_ibpa`,
:func:`turboflutter.plot.root_locus` and :func:`turboflutter.plot.stability_map`; importing it
warns (DeprecationWarning) and it will be removed.
"""

import warnings

from .plot import damping_ratio_vs_ibpa, root_locus, stability_map  # noqa: F401

__all__ = ["damping_ratio_vs_ibpa", "root_locus", "stability_map"]

warnings.warn("turboflutter.plot_flutter is deprecated: use turboflutter.plot (the same functions)",
              DeprecationWarning, stacklevel=2)

"""``python -m marinabench.cli``: the same as the ``marinabench`` console script."""

from . import main

main()

"""``python -m marinabench.cli``: the same as the ``marinabench`` console script."""

from marinabench.cli import main

main()

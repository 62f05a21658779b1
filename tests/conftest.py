"""`make test` runs the suite on every core (pytest-xdist, `-n auto`), then the tests marked
`alone` by themselves. The slow tests go first, so that each worker starts on one of them and
the quick ones fill in around them; in file order they came last, and the suite waited on
whichever worker drew two of them."""

from __future__ import annotations

import pytest


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)  # stable: file order kept

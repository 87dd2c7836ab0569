"""The repository these tests run in (the tests, unlike the package, belong to the checkout)."""

from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

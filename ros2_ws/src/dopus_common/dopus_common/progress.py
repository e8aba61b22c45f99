"""A dependency-free terminal progress bar for long work (dataset, training, sweeps)."""

from __future__ import annotations

import sys
import time
from collections.abc import Iterable, Iterator
from typing import TypeVar

T = TypeVar("T")


class Progress:
    """``with Progress(total, "train") as bar: bar.update(1, loss=0.3)``; draws on stderr."""

    def __init__(self, total: int | None, desc: str = "", width: int = 28, stream=None) -> None:
        self.total = total
        self.desc = desc
        self.width = width
        self.stream = stream or sys.stderr
        self.count = 0
        self.start = time.monotonic()
        self.fields: dict[str, object] = {}
        self._last_draw = 0.0
        self._drawn_count = -1

    def update(self, n: int = 1, **fields: object) -> None:
        self.count += n
        self.fields.update(fields)
        now = time.monotonic()
        interval = 0.2 if self.stream.isatty() else 10.0
        if now - self._last_draw > interval or (self.total and self.count >= self.total):
            self._last_draw = now
            self.draw()

    def _format_fields(self) -> str:
        parts = []
        for key, value in self.fields.items():
            parts.append(f"{key}={value:.4g}" if isinstance(value, float) else f"{key}={value}")
        return " ".join(parts)

    def draw(self) -> None:
        self._drawn_count = self.count
        elapsed = time.monotonic() - self.start
        if self.total:
            frac = min(1.0, self.count / self.total)
            filled = int(frac * self.width)
            bar = "#" * filled + "-" * (self.width - filled)
            eta = elapsed / frac - elapsed if frac > 0 else 0.0
            head = f"{self.desc} [{bar}] {self.count}/{self.total} {elapsed:.0f}s<{eta:.0f}s"
        else:
            head = f"{self.desc} {self.count} {elapsed:.0f}s"
        end = "\r" if self.stream.isatty() else "\n"
        self.stream.write(f"{head} {self._format_fields()}".rstrip() + end)
        self.stream.flush()

    def close(self) -> None:
        if self._drawn_count != self.count:
            self.draw()
        if self.stream.isatty():
            self.stream.write("\n")

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def progress(iterable: Iterable[T], total: int | None = None, desc: str = "") -> Iterator[T]:
    """Wrap an iterable with a progress bar."""
    if total is None and hasattr(iterable, "__len__"):
        total = len(iterable)  # type: ignore[arg-type]
    with Progress(total, desc) as bar:
        for item in iterable:
            yield item
            bar.update(1)

"""The one way config objects report a bad value: the key, the value and what is allowed, before any work."""

from __future__ import annotations

import math
from collections.abc import Iterable


def check_ranges(prefix: str, obj: object, checks: Iterable[tuple[str, bool, str]], finite: bool = False) -> None:
    """Raise ``ValueError("<prefix>.<key>=<value> is outside the allowed range <allowed>")`` for the first
    failed ``(key, ok, allowed)``; with ``finite`` a NaN or infinite value fails too."""
    for key, ok, allowed in checks:
        value = getattr(obj, key)
        if finite and isinstance(value, float) and not math.isfinite(value):
            ok = False
        if not ok:
            raise ValueError(f"{prefix}.{key}={value!r} is outside the allowed range {allowed}")

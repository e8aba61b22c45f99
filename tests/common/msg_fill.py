"""Fill any ROS message with distinctive deterministic values, to test round trips field by field."""

from __future__ import annotations

import importlib

_INTS = {"int8", "int16", "int32", "int64", "uint8", "uint16", "uint32", "uint64", "byte", "octet", "char"}
_FLOATS = {"float", "double"}


def _message_class(type_name: str):
    pkg, name = type_name.split("/")
    return getattr(importlib.import_module(f"{pkg}.msg"), name)


def _value(type_name: str, seed: int):
    if type_name in _INTS:
        return seed % 100 + 1
    if type_name in _FLOATS:
        return float(seed) + 0.25
    if type_name == "boolean":
        return seed % 2 == 1
    if type_name == "string":
        return f"value-{seed}"
    if type_name == "sequence<uint8>":
        return bytes((seed + i) % 256 for i in range(12))
    if type_name.startswith("sequence<"):
        inner = type_name[len("sequence<"):-1]
        return [_value(inner, seed + i) for i in range(2)]
    if "/" in type_name:
        return fill(_message_class(type_name)(), seed)
    raise NotImplementedError(type_name)


def fill(msg, seed: int = 1):
    """Set every field of ``msg`` (recursively) to a value derived from ``seed``; returns ``msg``."""
    for i, (field, type_name) in enumerate(msg.get_fields_and_field_types().items()):
        if field == "nanosec":
            setattr(msg, field, (seed * 1000 + i) % 1_000_000_000)
            continue
        setattr(msg, field, _value(type_name, seed + i))
    return msg


def message_types(package: str = "dopus_msgs") -> list[type]:
    """Every message class of a package (interfaces' own msgs only)."""
    module = importlib.import_module(f"{package}.msg")
    names = [n for n in dir(module) if not n.startswith("_")]
    return [getattr(module, n) for n in names if hasattr(getattr(module, n), "_TYPE_SUPPORT")]

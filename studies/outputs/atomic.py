"""Atomic writes of text and JSON (the mechanism is meshes.atomic.atomic_path, shared by all layers)."""
import json

from meshes.atomic import atomic_path

__all__ = ["atomic_path", "write_text", "write_json", "write_bytes"]


def write_text(path, text: str):
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def write_bytes(path, data: bytes):
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)


def write_json(path, data):
    write_text(path, json.dumps(data, indent=2) + "\n")

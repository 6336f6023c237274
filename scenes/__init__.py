"""Shipped scene files (TOML), one per reference bed (docs/runs, README)."""

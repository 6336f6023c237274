"""Shipped scene files (TOML), one per reference bed in CASES.md."""

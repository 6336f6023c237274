"""A scene and what it becomes: the TOML sections, their rules and effects, and the typed parameters each engine and the mesher take (only studies/ reads scenes)."""

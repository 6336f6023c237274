"""The code version recorded in every result: package version plus the git commit when known."""
import functools
import importlib.metadata
import pathlib
import subprocess


@functools.lru_cache(maxsize=1)
def code_version() -> str:
    try:
        version = importlib.metadata.version("spoutbed")
    except importlib.metadata.PackageNotFoundError:
        version = "unknown"
    root = pathlib.Path(__file__).resolve().parents[2]
    try:
        commit = subprocess.run(["git", "-C", str(root), "describe", "--always", "--dirty"],
                                capture_output=True, text=True, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        commit = ""
    return f"spoutbed {version}" + (f" ({commit})" if commit else "")

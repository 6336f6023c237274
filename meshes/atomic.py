"""Atomic file writes, shared by every layer: write to a temporary name beside the target, then
rename into place. A failure (bad input found late, an interrupted run, a full disk) never leaves a
partial or corrupt file under the final name."""
import contextlib
import os
import tempfile
from pathlib import Path


@contextlib.contextmanager
def atomic_path(path):
    """Yield a temporary path beside `path`; on success it replaces `path` (mode 0644), on error it
    is removed. An OSError that names no file (a full disk met by a write) or the temporary one is
    raised again naming `path`, so that its one-line report says which file could not be written."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}-", suffix=".tmp", dir=path.parent)
    except OSError as exc:      # a read-only or full disk: name the file that could not be written
        raise OSError(exc.errno, exc.strerror, str(path)) from exc
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        if exc.errno is not None and (exc.filename is None or str(exc.filename) == str(tmp)):
            raise OSError(exc.errno, exc.strerror or str(exc), str(path)) from exc
        raise
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_npz(path, arrays):
    """Write ``arrays`` {name: array} to the .npz ``path`` atomically and synced to disk: a zip of
    NAME.npy entries (numpy.lib.format, stored uncompressed, as numpy.savez writes them, so np.load
    reads it). The zip is closed even when a write fails (a full disk): numpy.savez leaves its zip
    open then, and the zip's clean-up at exit prints a second traceback after the one-line error."""
    import zipfile
    import numpy as np
    with atomic_path(path) as tmp, open(tmp, "wb") as fh:
        with zipfile.ZipFile(fh, "w", zipfile.ZIP_STORED, allowZip64=True) as archive:
            for name, value in arrays.items():
                with archive.open(name + ".npy", "w", force_zip64=True) as entry:
                    np.lib.format.write_array(entry, np.asanyarray(value), allow_pickle=False)
        fh.flush()
        os.fsync(fh.fileno())

"""meshes.atomic.write_npz, the checkpoint writer of both models: np.load reads what it writes, and a
write that fails midway (a full disk) leaves the previous file, no temporary file and nothing that
prints a second traceback when it is cleaned up (numpy.savez left its zip open: its clean-up printed
'Exception ignored in ZipFile.__del__ ... ValueError: seek of closed file' after the one-line error)."""
import errno
import gc
import sys

import numpy as np
import pytest

from meshes import atomic


def test_np_load_reads_every_array_back(tmp_path):
    arrays = {"x": np.arange(12.0).reshape(4, 3), "step": np.int64(7), "model": np.asarray("dem"),
              "empty": np.zeros((0, 2), dtype=np.int64)}
    atomic.write_npz(tmp_path / "c.npz", arrays)
    with np.load(tmp_path / "c.npz") as data:
        assert sorted(data.files) == sorted(arrays)
        for k, v in arrays.items():
            assert data[k].dtype == np.asarray(v).dtype and np.array_equal(data[k], v), k


def test_a_full_disk_midway_keeps_the_old_file_and_prints_nothing_more(tmp_path, monkeypatch):
    path = tmp_path / "c.npz"
    atomic.write_npz(path, {"x": np.ones(3)})
    before = path.read_bytes()
    written = []

    def full_after_one(fid, array, **kwargs):
        if written:
            raise OSError(errno.ENOSPC, "No space left on device")
        written.append(array)
        fid.write(b"\0" * 64)
    monkeypatch.setattr(np.lib.format, "write_array", full_after_one)
    unraisable = []
    monkeypatch.setattr(sys, "unraisablehook", unraisable.append)
    with pytest.raises(OSError) as failed:
        atomic.write_npz(path, {"a": np.zeros(8), "b": np.zeros(8)})
    assert failed.value.errno == errno.ENOSPC and failed.value.filename == str(path)   # the line names the file
    del failed
    gc.collect()
    assert unraisable == []
    assert path.read_bytes() == before and sorted(p.name for p in tmp_path.iterdir()) == ["c.npz"]


def test_a_file_that_cannot_be_created_is_named_not_its_temporary_name(tmp_path, monkeypatch):
    """A read-only or full disk met when the temporary file is created: the OSError names the
    target (`spoutbed report --out` on a read-only file system named '.r.html-9bexf8hg.tmp')."""
    import tempfile

    def read_only(*args, **kwargs):
        raise OSError(errno.EROFS, "Read-only file system", str(tmp_path / ".r.html-9bexf8hg.tmp"))
    monkeypatch.setattr(tempfile, "mkstemp", read_only)
    with pytest.raises(OSError) as failed:
        with atomic.atomic_path(tmp_path / "r.html"):
            pytest.fail("no temporary file should be given")
    assert failed.value.errno == errno.EROFS and failed.value.filename == str(tmp_path / "r.html")

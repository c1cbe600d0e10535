"""Atomic output: a failed write leaves the old file and no temporary behind."""

import os

import pytest

from drake6r.files import atomic_path, write_text_atomic


def test_failure_inside_the_block_keeps_the_old_file(tmp_path):
    target = tmp_path / "out" / "plan.csv"
    write_text_atomic(target, "old")
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        tmp.write_text("half")
        raise RuntimeError("planning failed late")
    assert target.read_text() == "old"
    assert sorted(p.name for p in target.parent.iterdir()) == ["plan.csv"]


def test_output_gets_the_umask_mode_not_mkstemps_0600(tmp_path):
    old = os.umask(0o022)
    try:
        path = write_text_atomic(tmp_path / "a.txt", "x")
    finally:
        os.umask(old)
    assert path.stat().st_mode & 0o777 == 0o644

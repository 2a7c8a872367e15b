"""Hostile scans and caches: a named refusal or a picture, never a crash, a
traceback or a hang. Whatever could kill the process (SIGBUS) or take the machine's memory runs
in a child process, under a memory limit where memory is the point."""

from __future__ import annotations

import numpy as np
import pytest
import tifffile

from app.scan import pyramid as pyr


def _noise(shape, dtype=np.uint8, seed=1):
    return np.random.default_rng(seed).integers(0, 256, size=shape).astype(dtype)


@pytest.mark.parametrize("compression", [None, "zlib"])
@pytest.mark.parametrize("extra", [1, 2])  # associated (premultiplied) and unassociated alpha
def test_grey_with_alpha_builds_its_pyramid(tmp_path, compression, extra):
    ga = _noise((600, 800, 2))
    path = tmp_path / "ga.tif"
    tifffile.imwrite(path, ga, photometric="minisblack", extrasamples=[extra],
                     compression=compression)
    p = pyr.build(path, tmp_path / "cache")
    assert p.info.channels == 1 and np.array_equal(np.asarray(p.levels[0]), ga[..., 0])
    grey = ga[..., 0].astype(np.int64)
    assert np.array_equal(p.levels[1], ((grey[0::2, 0::2] + grey[1::2, 0::2] + grey[0::2, 1::2]
                                         + grey[1::2, 1::2] + 2) // 4).astype(np.uint8))


def _cached(tmp_path):
    path = tmp_path / "s.tif"
    a = _noise((700, 900))
    tifffile.imwrite(path, a, compression="zlib")
    pyr.build(path, tmp_path / "cache")
    return path, a, tmp_path / "cache" / pyr.cache_key(path)


@pytest.mark.parametrize("meta", [
    "[1, 2]", "null", "7", '"text"', "{}", "not json", b"\xff\xfe",
    '{"version": 1}',
    '{"version": 1, "width": "900", "height": 700, "channels": 1, "dtype": "uint8", '
    '"format": "TIFF", "levels": 3, "level0": "cache"}',
    '{"version": 1, "width": 900, "height": 700, "channels": 1, "dtype": "float64", '
    '"format": "TIFF", "levels": 3, "level0": "cache"}',
    '{"version": 1, "width": 900, "height": 700, "channels": 1, "dtype": "uint8", '
    '"format": "TIFF", "levels": 99, "level0": "cache"}',
    '{"version": 1, "width": 901, "height": 700, "channels": 1, "dtype": "uint8", '
    '"format": "TIFF", "levels": 3, "level0": "cache"}',
    '{"version": 1, "width": 900, "height": 700, "channels": [], "dtype": "uint8", '
    '"format": "TIFF", "levels": 3, "level0": "cache"}',
])
def test_a_damaged_meta_json_is_dropped_and_rebuilt(tmp_path, meta):
    path, a, folder = _cached(tmp_path)
    target = folder / "meta.json"
    target.write_bytes(meta if isinstance(meta, bytes) else meta.encode())
    assert pyr.load_cached(path, tmp_path / "cache") is None
    assert not folder.exists()
    p = pyr.open_pyramid(path, tmp_path / "cache")
    assert np.array_equal(np.asarray(p.levels[0]), a)
    assert pyr.load_cached(path, tmp_path / "cache") is not None


@pytest.mark.parametrize("name", ["level1.npy", "hist.npy", "meta.json"])
def test_a_fifo_in_the_cache_is_not_opened(tmp_path, name):
    import os
    import threading

    path, a, folder = _cached(tmp_path)
    (folder / name).unlink()
    os.mkfifo(folder / name)
    result = []
    worker = threading.Thread(target=lambda: result.append(
        pyr.load_cached(path, tmp_path / "cache")), daemon=True)
    worker.start()
    worker.join(20)
    if worker.is_alive():  # release the open() that waits for a writer
        with open(folder / name, "wb"):
            pass
        pytest.fail("load_cached waited on a FIFO")
    assert result == [None] and not folder.exists()


def test_a_level_of_the_wrong_shape_is_dropped(tmp_path):
    path, a, folder = _cached(tmp_path)
    np.save(folder / "level1.npy", np.zeros((3, 3), np.uint8))
    assert pyr.load_cached(path, tmp_path / "cache") is None and not folder.exists()


# -- SIGBUS: a mapped page that is not there kills the process; every case runs in a child ------

def _child(code: str, *args, timeout=120):
    import subprocess
    import sys
    import textwrap
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code), *map(str, args)],
                          cwd=root, capture_output=True, text=True, timeout=timeout)


def test_a_full_disk_under_the_cache_is_an_oserror_not_sigbus(tmp_path, small_disk):
    cache = small_disk("2m")
    run = _child("""
            import errno, sys
            import numpy as np, tifffile
            from app.scan import pyramid as pyr
            path, cache = sys.argv[1], sys.argv[2]
            y, x = np.mgrid[0:3000, 0:3000]
            tifffile.imwrite(path, ((x + y) % 256).astype(np.uint8), compression="zlib")
            try:
                pyr.build(path, cache)  # 9 MB of level 0 and 3 MB of levels on 2 MB
            except OSError as exc:
                print(errno.errorcode[exc.errno])
            import os
            print(sorted(os.listdir(cache)))
            """, tmp_path / "smooth.tif", cache)
    assert run.returncode == 0, (run.returncode, run.stderr[-2000:])  # -7 is SIGBUS
    assert run.stdout.split("\n")[:2] == ["ENOSPC", "[]"]  # the half-built folder is gone


def test_a_scan_cut_short_while_a_band_is_read_raises(tmp_path):
    run = _child("""
        import os, sys
        import numpy as np, tifffile
        from app.scan import halve, pyramid as pyr
        from app.scan.reader import ScanError
        path, cache = sys.argv[1], sys.argv[2]
        a = np.arange(1500 * 1200, dtype=np.uint32).astype(np.uint8).reshape(1500, 1200)
        tifffile.imwrite(path, a)  # uncompressed: level 0 is read in place
        real = halve._half_band
        def cutting(band):  # the band was checked and handed over; then the file is cut
            os.truncate(path, 4096)
            return real(band)
        halve._half_band = cutting
        try:
            pyr.build(path, cache)
        except ScanError as exc:
            print(exc.kind)
        """, tmp_path / "s.tif", tmp_path / "cache")
    assert run.returncode == 0, (run.returncode, run.stderr[-2000:])
    assert run.stdout.split("\n")[0] == "changed"


def test_a_cached_level_cut_short_while_shown_raises_and_is_rebuilt(tmp_path):
    run = _child("""
        import os, sys
        import numpy as np, tifffile
        from app.scan import pyramid as pyr
        from app.scan.reader import ScanError
        path, cache = sys.argv[1], sys.argv[2]
        a = np.random.default_rng(3).integers(0, 256, (2000, 2000)).astype(np.uint8)
        tifffile.imwrite(path, a, compression="zlib")  # level 0 is cached, decoded
        p = pyr.build(path, cache)
        folder = os.path.join(cache, pyr.cache_key(path))
        for k in (0, 1):
            os.truncate(os.path.join(folder, f"level{k}.npy"), 200)  # a clean-up, a full disk
            try:
                int(p.tile(k, 3, 3).sum())  # as the view reads it into its picture
            except ScanError as exc:
                print(exc.kind)
        print(pyr.load_cached(path, cache))  # cut short: dropped
        p = pyr.open_pyramid(path, cache)
        print(np.array_equal(p.tile(0, 3, 3), a[768:1024, 768:1024]))
        """, tmp_path / "s.tif", tmp_path / "cache")
    assert run.returncode == 0, (run.returncode, run.stderr[-2000:])
    assert run.stdout.split("\n")[:4] == ["cache_changed", "cache_changed", "None", "True"]


# -- decompression bombs: refused from the header, in bounded memory; out of memory said so ----

def _png_of_zeros(path, side: int) -> None:
    """A grey PNG of side² zeros, written row by row (never the whole image in memory)."""
    import struct
    import zlib

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    z = zlib.compressobj(9)
    row = bytes(side + 1)
    idat = b"".join(z.compress(row) for _ in range(side)) + z.flush()
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", side, side,
                                                                       8, 0, 0, 0, 0))
                     + chunk(b"IDAT", idat) + chunk(b"IEND", b""))


def _jpeg_claiming(path, side: int) -> None:
    """A tiny JPEG whose frame header claims side × side pixels."""
    import io as _io
    import struct

    from PIL import Image

    buf = _io.BytesIO()
    Image.new("RGB", (8, 8), (90, 90, 90)).save(buf, "JPEG")
    data = bytearray(buf.getvalue())
    sof = data.index(b"\xff\xc0")
    data[sof + 5:sof + 9] = struct.pack(">HH", side, side)
    path.write_bytes(bytes(data))


def _tiff_of_zeros(path, side: int) -> None:
    import itertools

    tiles = itertools.repeat(np.zeros((256, 256), np.uint8))  # as many as it takes
    tifffile.imwrite(path, tiles, shape=(side, side), dtype=np.uint8, tile=(256, 256),
                     compression="zlib")


@pytest.mark.parametrize("make,name", [(_png_of_zeros, "zeros.png"),
                                       (_jpeg_claiming, "claims.jpg"),
                                       (_tiff_of_zeros, "zeros.tif")])
def test_a_decompression_bomb_is_refused_before_it_is_decoded(tmp_path, make, name):
    path = tmp_path / name
    make(path, 12000)  # 144 Mpx from a few hundred bytes or KB
    run = _child("""
        import resource, sys
        from app.scan import pyramid as pyr
        from app.scan.reader import ScanError
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        used = int(open("/proc/self/statm").read().split()[0]) * resource.getpagesize()
        resource.setrlimit(resource.RLIMIT_AS, (used + (120 << 20), hard))  # not the image
        try:
            pyr.build(sys.argv[1], sys.argv[2])
        except ScanError as exc:
            print(exc.kind)
            print(exc)
        import os
        print(os.listdir(sys.argv[2]) if os.path.isdir(sys.argv[2]) else [])
        """, path, tmp_path / "cache")
    assert run.returncode == 0, (run.returncode, run.stderr[-2000:])
    kind, said, cache = run.stdout.split("\n")[:3]
    assert kind == "bomb" and "144 Mpx" in said and "decompression bomb" in said
    assert cache == "[]"  # no 144 MB level 0 written for it


def test_out_of_memory_while_decoding_is_said_as_such(tmp_path):
    from PIL import Image

    path = tmp_path / "noise.png"
    Image.fromarray(_noise((3000, 4000, 3))).save(path, compress_level=0)  # 36 MB, ratio 1
    run = _child("""
        import resource, sys
        from app.scan import pyramid as pyr
        from app.scan.reader import ScanError
        import PIL.PngImagePlugin  # loaded before the limit
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        used = int(open("/proc/self/statm").read().split()[0]) * resource.getpagesize()
        resource.setrlimit(resource.RLIMIT_AS, (used + (30 << 20), hard))  # less than the image
        try:
            pyr.build(sys.argv[1], sys.argv[2])
        except ScanError as exc:
            print(exc.kind)
        """, path, tmp_path / "cache")
    assert run.returncode == 0, (run.returncode, run.stderr[-2000:])
    assert run.stdout.split("\n")[0] == "memory"


@pytest.mark.parametrize("name,shape,mode", [
    ("g8.png", (301, 407), None), ("g16.png", (301, 407), None), ("rgb.png", (301, 407, 3), None),
    ("rgba.png", (301, 407, 4), None), ("la.png", (301, 407, 2), "LA"),
    ("p.png", (301, 407, 3), "P"), ("g.jpg", (301, 407), None), ("rgb.jpg", (301, 407, 3), None),
])
def test_a_png_or_jpeg_decoded_into_the_cache_equals_pillows_picture(tmp_path, name, shape,
                                                                     mode):
    from PIL import Image

    from app.scan import direct
    from app.scan.reader import open_scan

    a = _noise(shape, np.uint16 if "16" in name else np.uint8, seed=4)
    image = Image.fromarray(a, mode) if mode in ("LA", None) else \
        Image.fromarray(a).convert(mode)
    path = tmp_path / name
    image.save(path)
    source = open_scan(path)
    want = np.zeros(source.info.shape, source.info.dtype)
    with pytest.MonkeyPatch.context() as mp:  # Pillow's own reading, for the reference
        mp.setattr("app.scan.reader.decode_direct", lambda *_a: False)
        source.decode_into(want)
    got = np.zeros_like(want)
    used = direct.decode_direct(path, source.info.format, source.mode, got)
    assert used == (name in ("g8.png", "g16.png", "rgb.png", "g.jpg", "rgb.jpg"))
    if used:
        assert np.array_equal(got, want)
    truncated = tmp_path / ("cut" + path.suffix)
    truncated.write_bytes(path.read_bytes()[:len(path.read_bytes()) // 2])
    from app.scan.reader import ScanError

    with pytest.raises(ScanError) as caught:  # a damaged stream: named, never grey or a crash
        open_scan(truncated).decode_into(np.zeros_like(want))
    assert caught.value.kind == "truncated"


def test_the_tiles_of_one_row_of_a_repaint_share_one_read(tmp_path, monkeypatch):
    from app.scan import filearray

    a = _noise((1000, 3000))
    path = tmp_path / "raw.tif"
    tifffile.imwrite(path, a)  # read in place
    p = pyr.build(path, tmp_path / "cache")
    reads = []
    real = filearray._pread
    monkeypatch.setattr(filearray, "_pread", lambda fd, n, off: reads.append(n) or real(fd, n,
                                                                                        off))
    for tx in range(p.tiles(0)[0]):
        assert np.array_equal(p.tile(0, tx, 1), a[256:512, tx * 256:(tx + 1) * 256])
    assert len(reads) == 1  # was one read per row of each tile: 256 × 12


def test_a_codec_missing_from_the_install_falls_back_to_pillow(tmp_path, monkeypatch):
    """A trimmed bundle lacked imagecodecs' PNG codec: every PNG scan was 'truncated'."""
    import imagecodecs
    from PIL import Image

    from app.scan import direct
    from app.scan.reader import open_scan

    path = tmp_path / "g8.png"
    Image.fromarray((np.arange(64 * 48) % 251).astype(np.uint8).reshape(48, 64)).save(path)

    def missing(*_a, **_k):
        raise imagecodecs.DelayedImportError("could not import name 'png_decode'")

    monkeypatch.setattr(imagecodecs, "png_decode", missing)
    source = open_scan(path)
    out = np.zeros(source.info.shape, source.info.dtype)
    assert direct.decode_direct(path, source.info.format, source.mode, out) is False
    source.decode_into(out)  # Pillow reads it instead
    assert np.array_equal(out, np.asarray(Image.open(path)))

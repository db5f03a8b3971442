"""map_server file format: reading real lab maps, map_saver output, bad files."""

import math
import os

import numpy as np
import pytest

from map_files.map_io import (MapError, OccupancyMap, centred_origin, corner_of_centred_origin, load_map,
                              read_pgm, save_map)

LAB_MAPS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "maps", "lab")
REAL_MAPS = [os.path.join(LAB_MAPS, name, "saved-map.yaml") for name in ("5token_full", "7token_round")]

YAML_TEMPLATE = ("image: {image}\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\nnegate: {negate}\n"
                 "occupied_thresh: {occ}\nfree_thresh: {free}\n")


def write_map(folder, pixels, negate=0, occ=0.65, free=0.196, ascii_pgm=False, extra=""):
    """A map YAML + PGM from a pixel array (row 0 = top of the image)."""
    height, width = pixels.shape
    pgm = os.path.join(str(folder), "m.pgm")
    if ascii_pgm:
        body = "\n".join(" ".join(str(v) for v in row) for row in pixels)
        with open(pgm, "w") as f:
            f.write("P2\n# a comment\n%d %d\n255\n%s\n" % (width, height, body))
    else:
        with open(pgm, "wb") as f:
            f.write(b"P5\n%d %d\n255\n" % (width, height) + pixels.astype(np.uint8).tobytes())
    path = os.path.join(str(folder), "m.yaml")
    with open(path, "w") as f:
        f.write(YAML_TEMPLATE.format(image="m.pgm", negate=negate, occ=occ, free=free) + extra)
    return path


@pytest.mark.parametrize("path", REAL_MAPS)
def test_real_lab_map_loads_with_flipped_rows(path):
    grid = load_map(path)
    pixels = read_pgm(os.path.join(os.path.dirname(path), "saved-map.pgm"))
    assert grid.data.dtype == np.int8
    assert grid.data.shape == pixels.shape
    assert grid.origin == (-10.0, -10.0, 0.0)
    assert grid.resolution in (0.02, 0.05)
    # Row 0 of the grid is the image's bottom row.
    expected = np.where(pixels[::-1] == 254, 0, np.where(pixels[::-1] == 0, 100, -1))
    assert np.array_equal(grid.data, expected)
    assert (grid.data == 100).sum() > 300 and (grid.data == 0).sum() > 1000


@pytest.mark.parametrize("path", REAL_MAPS)
def test_resaving_a_real_map_reproduces_map_saver_bytes(path, tmp_path):
    save_map(str(tmp_path / "copy"), load_map(path))
    folder = os.path.dirname(path)
    with open(os.path.join(folder, "saved-map.pgm"), "rb") as f:
        original_pgm = f.read()
    with open(str(tmp_path / "copy.pgm"), "rb") as f:
        assert f.read() == original_pgm
    with open(os.path.join(folder, "saved-map.yaml")) as f:
        original_yaml = f.read()
    with open(str(tmp_path / "copy.yaml")) as f:
        assert f.read() == original_yaml.replace("saved-map.pgm", "copy.pgm")


def test_save_map_trinary_and_round_trip(tmp_path):
    data = np.array([[0, 10, 25, 26], [50, 64, 65, 100], [-1, -1, 0, 100]], dtype=np.int8)
    grid = OccupancyMap(data, 0.05, (1.5, -2.0, 0.25))
    yaml_path = save_map(str(tmp_path / "out"), grid)
    assert yaml_path == str(tmp_path / "out.yaml")
    pixels = read_pgm(str(tmp_path / "out.pgm"))
    # map_saver: <= 25 free (254), >= 65 occupied (0), the rest unknown (205).
    assert pixels[::-1].tolist() == [[254, 254, 254, 205], [205, 205, 0, 0], [205, 205, 254, 0]]
    loaded = load_map(yaml_path)
    assert loaded.data.tolist() == [[0, 0, 0, -1], [-1, -1, 100, 100], [-1, -1, 0, 100]]
    assert loaded.origin == (1.5, -2.0, 0.25)
    assert sorted(os.listdir(str(tmp_path))) == ["out.pgm", "out.yaml"]   # no temp files left


def test_save_map_replaces_existing_files(tmp_path):
    first = OccupancyMap(np.zeros((2, 2)), 0.1)
    second = OccupancyMap(np.full((3, 4), 100), 0.1)
    save_map(str(tmp_path / "m"), first)
    save_map(str(tmp_path / "m"), second)
    assert load_map(str(tmp_path / "m.yaml")).data.shape == (3, 4)


def test_thresholds_and_negate_follow_map_server(tmp_path):
    # p = (255 - v) / 255: 0 -> 1.0, 100 -> 0.61, 120 -> 0.53, 210 -> 0.18, 255 -> 0.
    pixels = np.array([[0, 100, 120, 210, 255]])
    loaded = load_map(write_map(tmp_path, pixels))
    assert loaded.data.tolist() == [[100, -1, -1, 0, 0]]
    stricter = load_map(write_map(tmp_path, pixels, occ=0.5, free=0.1))
    assert stricter.data.tolist() == [[100, 100, 100, -1, 0]]
    negated = load_map(write_map(tmp_path, pixels, negate=1))
    # negate: p = v / 255, so 100 -> 0.39 is unknown and 210 -> 0.82 occupied.
    assert negated.data.tolist() == [[0, -1, -1, 100, 100]]


def test_scale_mode_and_ascii_pgm(tmp_path):
    pixels = np.array([[0, 120, 255]])
    loaded = load_map(write_map(tmp_path, pixels, ascii_pgm=True, extra="mode: scale\n"))
    ratio = ((255 - 120) / 255.0 - 0.196) / (0.65 - 0.196)
    assert loaded.data.tolist() == [[100, int(1 + 98 * ratio), 0]]


def test_sixteen_bit_pgm_is_rescaled(tmp_path):
    pgm = tmp_path / "m.pgm"
    pgm.write_bytes(b"P5 2 1 65535\n" + np.array([0, 65535], dtype=">u2").tobytes())
    assert read_pgm(str(pgm)).tolist() == [[0, 255]]


def test_missing_yaml(tmp_path):
    with pytest.raises(MapError, match="nothing.yaml: cannot read map yaml"):
        load_map(str(tmp_path / "nothing.yaml"))


def test_malformed_yaml(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(u"image: [unclosed\n")
    with pytest.raises(MapError, match="bad.yaml: malformed YAML"):
        load_map(str(path))


@pytest.mark.parametrize("key", ["image", "resolution", "origin", "negate",
                                 "occupied_thresh", "free_thresh"])
def test_missing_key(tmp_path, key):
    path = write_map(tmp_path, np.zeros((2, 2)))
    lines = [line for line in open(path).read().splitlines() if not line.startswith(key + ":")]
    with open(path, "w") as f:
        f.write("\n".join(lines))
    with pytest.raises(MapError, match="missing key '%s'" % key):
        load_map(path)


def test_wrong_types(tmp_path):
    path = write_map(tmp_path, np.zeros((2, 2)))
    text = open(path).read()
    for bad, message in ((("resolution: 0.05", "resolution: fine"), "'resolution' must be a number"),
                         (("origin: [-1.0, -2.0, 0.0]", "origin: [1, 2]"), "'origin' must be"),
                         (("resolution: 0.05", "resolution: -1"), "must be positive")):
        with open(path, "w") as f:
            f.write(text.replace(*bad))
        with pytest.raises(MapError, match=message):
            load_map(path)


def test_missing_image(tmp_path):
    path = write_map(tmp_path, np.zeros((2, 2)))
    os.remove(str(tmp_path / "m.pgm"))
    with pytest.raises(MapError, match="image file .*m.pgm' not found"):
        load_map(path)


@pytest.mark.parametrize("occ,free", [(0.3, 0.5), (1.5, 0.2), (0.65, -0.1), (0.5, 0.5)])
def test_invalid_thresholds(tmp_path, occ, free):
    with pytest.raises(MapError, match="invalid thresholds"):
        load_map(write_map(tmp_path, np.zeros((2, 2)), occ=occ, free=free))


def test_image_not_a_pgm(tmp_path):
    path = write_map(tmp_path, np.zeros((2, 2)))
    (tmp_path / "m.pgm").write_bytes(b"\x89PNG\r\n\x1a\n" + b"\0" * 32)
    with pytest.raises(MapError, match="not a PGM image"):
        load_map(path)


def test_truncated_pgm(tmp_path):
    path = write_map(tmp_path, np.zeros((2, 2)))
    (tmp_path / "m.pgm").write_bytes(b"P5\n4 4\n255\n" + b"\0" * 5)
    with pytest.raises(MapError, match="truncated"):
        load_map(path)


@pytest.mark.parametrize("yaw", [0.0, 0.7, -2.0])
def test_a_centred_origin_lies_half_a_cell_into_cell_0_along_the_map_axes(yaw):
    corner = (1.0, -2.0, yaw)
    centre = centred_origin(corner, 0.05)
    # The centre is half a cell along the map's x and y axes from the corner.
    along_x = (centre[0] - corner[0]) * math.cos(yaw) + (centre[1] - corner[1]) * math.sin(yaw)
    along_y = -(centre[0] - corner[0]) * math.sin(yaw) + (centre[1] - corner[1]) * math.cos(yaw)
    assert (along_x, along_y, centre[2]) == pytest.approx((0.025, 0.025, yaw))
    assert corner_of_centred_origin(centre, 0.05) == pytest.approx(corner)

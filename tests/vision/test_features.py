"""ORB + FLANN-LSH + RANSAC homography on real images (../shared/data/features) and OpenCV's edge cases."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from conftest import shared_data
from pickplace.vision.features import (
    DescriptorIndex,
    Features,
    find_homography,
    is_convex_quad,
    match,
    orb_features,
    perspective_transform,
)


def _read(name: str, flags: int = cv2.IMREAD_COLOR) -> np.ndarray:
    img = cv2.imread(str(shared_data("features", name)), flags)
    assert img is not None, name
    return img


def test_box_found_in_scene():
    # README of the data: ORB(1000)+FLANN-LSH gives ~46 good matches / 41 RANSAC inliers; measured here
    # over 30 LSH index builds: 34-43 inliers. The done-when bound is 30.
    cv2.setRNGSeed(0)
    box = _read("box.png", cv2.IMREAD_GRAYSCALE)
    scene = _read("box_in_scene.png")
    fb = orb_features(box, n=1000)
    fs = orb_features(scene, n=1000)
    m = match(fb.descriptors, fs.descriptors, ratio=0.75)
    hr = find_homography(fb.points[m[:, 0]], fs.points[m[:, 1]], threshold_px=3.0)
    assert hr.found, hr.reason
    assert hr.n_inliers >= 30
    h, w = box.shape
    quad = perspective_transform(hr.H, [[0, 0], [w, 0], [w, h], [0, h]])
    assert is_convex_quad(quad, min_area=1000)
    # the box occupies the scene's left-centre region (visible in the image): its quad lies inside
    assert np.all(quad >= 0) and np.all(quad[:, 0] < scene.shape[1]) and np.all(quad[:, 1] < scene.shape[0])


def test_graf_homography_matches_ground_truth():
    cv2.setRNGSeed(0)
    g1 = _read("graf1.png")
    g3 = _read("graf3.png")
    fs = cv2.FileStorage(str(shared_data("features", "H1to3p.xml")), cv2.FILE_STORAGE_READ)
    H13 = fs.getNode("H13").mat()
    fs.release()
    f1 = orb_features(g1, n=2000)
    f3 = orb_features(g3, n=2000)
    m = match(f1.descriptors, f3.descriptors, ratio=0.75)
    hr = find_homography(f1.points[m[:, 0]], f3.points[m[:, 1]], threshold_px=3.0)
    assert hr.found
    h, w = g1.shape[:2]
    corners = np.array([[0, 0], [w - 1, 0], [w - 1, h - 1], [0, h - 1]], float)
    err = np.linalg.norm(perspective_transform(hr.H, corners) - perspective_transform(H13, corners), axis=1)
    # measured 2.6 px mean (data README: 3.1 px); done-when bound 5 px
    assert err.mean() < 5.0


def test_descriptor_index_equals_match_semantics():
    cv2.setRNGSeed(1)
    box = _read("box.png", cv2.IMREAD_GRAYSCALE)
    scene = _read("box_in_scene.png")
    fb = orb_features(box, n=800)
    fs = orb_features(scene, n=800)
    idx = DescriptorIndex(fb.descriptors)
    m = idx.match(fs.descriptors, ratio=0.75)  # query = scene, train = template
    assert m.shape[1] == 2 and m.dtype.kind == "i" and len(m) >= 20
    assert m[:, 0].max() < len(fs) and m[:, 1].max() < len(fb)
    hr = find_homography(fb.points[m[:, 1]], fs.points[m[:, 0]], 3.0)
    assert hr.found and hr.n_inliers >= 15


@pytest.mark.parametrize(("tables", "key", "level"), [(6, 12, 1), (3, 10, 2)])
def test_descriptor_index_lsh_finds_flanns_neighbours(tables, key, level):
    # the compiled LSH search against cv2.flann_Index built from the same RNG state: the same two
    # neighbours and distances for every query, those with fewer than two found included (biased
    # descriptor bits fill some buckets and leave others empty, as ORB's do)
    from pickplace.vision._kernels import lsh_knn2

    rng = np.random.default_rng(2)
    train = rng.integers(0, 256, (900, 32), dtype=np.uint8) & rng.integers(0, 256, (900, 32), dtype=np.uint8)
    flips = (rng.random((300, 32)) < 0.05).astype(np.uint8) << rng.integers(0, 8, (300, 32)).astype(np.uint8)
    query = np.vstack([train[:300] ^ flips, rng.integers(0, 256, (300, 32), dtype=np.uint8)])
    for seed in (0, 9):
        di = DescriptorIndex(train, tables, key, level, seed=seed)
        cv2.setRNGSeed(seed)
        ref = cv2.flann_Index(
            train, {"algorithm": 6, "table_number": tables, "key_size": key, "multi_probe_level": level}
        )
        i_ref, d_ref = ref.knnSearch(query, 2, params={"checks": 50})
        i_got, d_got = lsh_knn2(query.view(np.uint64), di._words, *di._tables)
        assert np.array_equal(i_got, i_ref) and np.array_equal(d_got, d_ref)
        if level == 1:
            assert (i_ref[:, 1] < 0).any()  # (the case of a missing second neighbour is exercised)
        # and the ratio test on them
        ok = (i_ref[:, 1] >= 0) & (d_ref[:, 0] < 0.8 * d_ref[:, 1])
        assert di.match(query, 0.8).tolist() == np.column_stack([np.flatnonzero(ok), i_ref[ok, 0]]).tolist()


def test_edge_cases_no_keypoints_and_short_train_sets():
    blank = np.full((120, 160), 128, np.uint8)
    f = orb_features(blank, n=500)
    assert len(f) == 0 and f.descriptors.shape == (0, 32) and f.descriptors.dtype == np.uint8
    # an all-zero mask gives no features (OpenCV would still run)
    rng = np.random.default_rng(0)
    noise = rng.integers(0, 255, (200, 200), dtype=np.uint8)
    assert len(orb_features(noise, np.zeros_like(noise), 200)) == 0
    fn = orb_features(noise, n=300)
    assert len(fn) > 50
    # a mask is "non-zero inside", whatever its values and type: the same keypoints
    disc = np.zeros_like(noise)
    cv2.circle(disc, (100, 100), 40, 1, -1)
    fm = orb_features(noise, disc, 300)
    assert len(fm) > 20 and np.all(np.hypot(*(fm.points - 100).T) < 41)
    for other in (disc * 255, disc.astype(bool), disc.astype(np.float32) * 0.5):
        fo = orb_features(noise, other, 300)
        assert np.array_equal(fo.points, fm.points) and np.array_equal(fo.descriptors, fm.descriptors)
    # None / empty / a single train descriptor: no matches, never an assertion inside OpenCV
    assert match(None, fn.descriptors).shape == (0, 2)
    assert match(fn.descriptors, None).shape == (0, 2)
    assert match(fn.descriptors, fn.descriptors[:1]).shape == (0, 2)
    assert DescriptorIndex(fn.descriptors[:1]).match(fn.descriptors).shape == (0, 2)
    assert DescriptorIndex(None).match(fn.descriptors).shape == (0, 2)
    # two train descriptors is the smallest set the ratio test works with
    m = match(fn.descriptors[:2], fn.descriptors[:2], ratio=0.99)
    assert set(map(tuple, m.tolist())) <= {(0, 0), (1, 1)}
    with pytest.raises(ValueError):
        match(fn.descriptors.astype(np.float32), fn.descriptors)
    # too few matches for a homography: reported, not raised
    hr = find_homography(np.zeros((3, 2)), np.zeros((3, 2)))
    assert not hr.found and "need" in hr.reason and hr.inliers.shape == (3,)
    # degenerate (all the same point)
    hr = find_homography(np.ones((20, 2)), np.ones((20, 2)))
    assert not hr.found


def test_homography_on_synthetic_correspondences():
    rng = np.random.default_rng(3)
    H = np.array([[0.9, 0.1, 30.0], [-0.05, 1.1, 12.0], [1e-4, -2e-4, 1.0]])
    src = rng.uniform(0, 400, (200, 2))
    dst = perspective_transform(H, src) + rng.normal(0, 0.3, (200, 2))
    out = rng.choice(200, 60, replace=False)
    dst[out] = rng.uniform(0, 400, (60, 2))  # 30 % outliers
    hr = find_homography(src, dst, 2.0)
    assert hr.found
    assert hr.inliers[out].sum() <= 3
    assert hr.n_inliers >= 130
    grid = rng.uniform(0, 400, (50, 2))
    assert np.abs(perspective_transform(hr.H, grid) - perspective_transform(H, grid)).max() < 0.5


def test_convex_quad_and_feature_transforms():
    assert is_convex_quad([[0, 0], [10, 0], [10, 10], [0, 10]])
    assert not is_convex_quad([[0, 0], [10, 10], [10, 0], [0, 10]])  # self-intersecting (bow tie)
    assert not is_convex_quad([[0, 0], [10, 0], [2, 2], [0, 10]])  # concave
    assert not is_convex_quad([[0, 0], [1, 0], [2, 0], [3, 0]])  # degenerate
    assert not is_convex_quad([[0, 0], [1, 0], [1, 1]])
    f = Features(np.array([[1.0, 2.0]]), np.zeros((1, 32), np.uint8), np.array([4.0]), np.array([0.0]))
    g = f.transformed(0.5, (10, 20))
    assert np.allclose(g.points, [[10.5, 21.0]]) and np.allclose(g.sizes, [2.0])
    assert len(Features.concatenate([Features.empty(), f, f])) == 2


def test_exact_index_finds_the_true_two_nearest_neighbours():
    rng = np.random.default_rng(3)
    train = rng.integers(0, 256, (300, 32), dtype=np.uint8)
    # queries: train descriptors with a few bits flipped (a clear nearest one), and random ones
    near = train[:40].copy()
    near[:, :2] ^= rng.integers(0, 256, (40, 2), dtype=np.uint8)
    query = np.vstack([near, rng.integers(0, 256, (60, 32), dtype=np.uint8)])
    bits = np.unpackbits(query[:, None, :] ^ train[None, :, :], axis=2).sum(axis=2)  # (Q, T) oracle
    order = np.argsort(bits, axis=1, kind="stable")
    d1 = bits[np.arange(len(query)), order[:, 0]]
    d2 = bits[np.arange(len(query)), order[:, 1]]
    want = np.flatnonzero(d1 < 0.8 * d2)
    m = DescriptorIndex(train, exact=True).match(query, ratio=0.8)
    assert m[:, 0].tolist() == want.tolist()
    assert np.array_equal(bits[m[:, 0], m[:, 1]], d1[want])  # the nearest (any of equal distance)
    assert set(range(40)) <= set(m[:, 0].tolist())  # every near copy passes the ratio test
    assert (m[:40, 1] == np.arange(40)).all()
    # one-to-one keeps the nearest query per train descriptor
    dup = np.vstack([train[:1], train[:1] ^ np.uint8(1)])
    assert DescriptorIndex(train, exact=True).match(dup, 0.9, one_to_one=True).tolist() == [[0, 0]]
    assert DescriptorIndex(train[:1], exact=True).match(query).shape == (0, 2)

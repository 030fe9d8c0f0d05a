"""HSV segmentation with hue wrap-around, morphology and shape filters, on images drawn with cv2."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from pickplace.vision.segment import (
    SegmentOptions,
    clean_mask,
    find_blobs,
    hsv_mask,
    hsv_masks,
    segment,
)


def _bgr_of_hsv(h: int, s: int, v: int) -> tuple[int, int, int]:
    px = cv2.cvtColor(np.uint8([[[h, s, v]]]), cv2.COLOR_HSV2BGR)[0, 0]
    return int(px[0]), int(px[1]), int(px[2])


def _scene(rng: np.random.Generator) -> tuple[np.ndarray, dict]:
    img = np.full((360, 480, 3), (100, 105, 110), np.uint8)
    # a red quad whose hue straddles 0 (left half hue 175, right half hue 4)
    quad = np.array([[60, 80], [170, 60], [190, 150], [80, 170]], np.int32)
    cv2.fillPoly(img, [quad], _bgr_of_hsv(175, 220, 200))
    cv2.fillPoly(
        img, [np.array([[125, 70], [170, 60], [190, 150], [135, 160]], np.int32)], _bgr_of_hsv(4, 220, 200)
    )
    # a dark text-like stroke inside the red quad (a hole the closing must fill)
    cv2.line(img, (90, 110), (150, 120), (20, 20, 60), 3)
    # a green ellipse (can top seen obliquely) and a thin green line (rejected by aspect)
    cv2.ellipse(img, (330, 250), (50, 30), 15, 0, 360, _bgr_of_hsv(60, 200, 180), -1)
    cv2.line(img, (250, 40), (450, 48), _bgr_of_hsv(60, 200, 180), 4)
    # specks of red noise (removed by the opening)
    for _ in range(40):
        x, y = rng.integers(0, 480), rng.integers(200, 360)
        img[y, x] = _bgr_of_hsv(2, 230, 200)
    noisy = np.clip(img.astype(np.int16) + rng.normal(0, 2, img.shape).round().astype(np.int16), 0, 255)
    return noisy.astype(np.uint8), {"quad": quad}


def test_hue_wrap_around_keeps_both_ends():
    img = np.zeros((2, 3, 3), np.uint8)
    img[0, 0] = _bgr_of_hsv(176, 200, 200)
    img[0, 1] = _bgr_of_hsv(3, 200, 200)
    img[0, 2] = _bgr_of_hsv(90, 200, 200)
    img[1, 0] = _bgr_of_hsv(176, 50, 200)  # too little saturation
    m = hsv_mask(img, (170, 120, 50), (8, 255, 255))
    assert m.tolist() == [[255, 255, 0], [0, 0, 0]]
    # the same range without wrap-around semantics would keep nothing
    assert hsv_mask(img, (8, 120, 50), (170, 255, 255))[0, 0] == 0
    with pytest.raises(ValueError):
        hsv_mask(img[..., 0], (0, 0, 0), (10, 255, 255))


def test_hsv_masks_in_one_pass_equal_hsv_mask_each():
    # every hue, saturation and value against ranges with and without the hue wrap, at the bounds,
    # more than eight of them (two passes)
    rng = np.random.default_rng(4)
    hsv = np.stack(
        [rng.integers(0, 180, (64, 80)), rng.integers(0, 256, (64, 80)), rng.integers(0, 256, (64, 80))],
        axis=2,
    ).astype(np.uint8)
    hsv[0, :3] = [[170, 120, 50], [8, 255, 255], [9, 120, 50]]  # on and just off the red range's bounds
    ranges = [((170, 120, 50), (8, 255, 255)), ((50, 120, 50), (70, 255, 255)), ((0, 0, 0), (179, 255, 255))]
    ranges += [((int(a), int(b), 40), (int(a) + 25, 255, int(c))) for a, b, c in rng.integers(0, 160, (7, 3))]
    ranges += [((175, 0, 0), (3, 80, 200))]
    img = cv2.cvtColor(hsv, cv2.COLOR_HSV2BGR)
    got = hsv_masks(hsv, ranges)
    assert len(got) == len(ranges) == 11
    for (lo, hi), m in zip(ranges, got, strict=True):
        ref = hsv_mask(img, lo, hi, hsv=hsv)
        assert m.dtype == np.uint8 and m.shape == ref.shape
        assert np.array_equal(m, ref), (lo, hi)
    assert got[0][0, :3].tolist() == [255, 255, 0]
    assert got[2].all() and 0 < np.count_nonzero(got[0]) < got[0].size
    # the bounding boxes found in the same pass: cv2.boundingRect's, zeros for an empty mask
    masks, boxes = hsv_masks(hsv, ranges + [((180, 0, 0), (180, 255, 255))], boxes=True)
    assert not masks[-1].any() and boxes[-1] == (0, 0, 0, 0)
    for m, b in zip(masks, boxes, strict=True):
        assert b == tuple(cv2.boundingRect(m))
    one = np.zeros((9, 7, 3), np.uint8)
    one[6, 2] = (60, 200, 200)
    assert hsv_masks(one, [((50, 120, 50), (70, 255, 255))], boxes=True)[1] == [(2, 6, 1, 1)]


def test_segment_with_the_masks_boxes_is_segment_of_the_image():
    img, _ = _scene(np.random.default_rng(3))
    hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV)
    ranges = [
        ((170, 120, 50), (8, 255, 255)),
        ((50, 120, 50), (70, 255, 255)),
        ((100, 250, 250), (101, 255, 255)),
    ]
    masks, boxes = hsv_masks(hsv, ranges, boxes=True)
    assert boxes[2] == (0, 0, 0, 0)
    for (lo, hi), m, b in zip(ranges, masks, boxes, strict=True):
        ref_mask, ref = segment(img, lo, hi)
        got_mask, got = segment(img, lo, hi, raw=m, raw_box=b)
        assert np.array_equal(got_mask, ref_mask)
        assert [x.to_dict() for x in got] == [x.to_dict() for x in ref]
        assert all(np.array_equal(x.mask, y.mask) for x, y in zip(got, ref, strict=True))
    assert len(segment(img, *ranges[0], raw=masks[0], raw_box=boxes[0])[1]) == 1


def test_segment_red_wraps_fills_holes_and_drops_specks():
    img, truth = _scene(np.random.default_rng(0))
    mask, blobs = segment(img, (170, 120, 50), (8, 255, 255), SegmentOptions(open_px=3, close_px=9))
    assert len(blobs) == 1
    b = blobs[0]
    ref = np.zeros(img.shape[:2], np.uint8)
    cv2.fillPoly(ref, [truth["quad"]], 255)
    inter = np.logical_and(b.mask > 0, ref > 0).sum()
    union = np.logical_or(b.mask > 0, ref > 0).sum()
    assert inter / union > 0.97
    m = cv2.moments(ref, binaryImage=True)
    assert np.allclose(b.centroid, [m["m10"] / m["m00"], m["m01"] / m["m00"]], atol=1.0)
    assert abs(b.area - cv2.contourArea(truth["quad"].astype(np.float32))) < 0.04 * b.area
    assert b.contour.ndim == 2 and b.contour.shape[1] == 2 and b.contour.dtype == np.float64
    assert b.solidity > 0.95 and b.aspect < 2
    assert b.rect_corners().shape == (4, 2)
    x, y, w, h = b.bbox
    assert x <= truth["quad"][:, 0].min() + 1 and x + w >= truth["quad"][:, 0].max() - 1
    assert b.to_dict()["bbox"] == list(b.bbox)


def test_shape_filters_reject_lines_and_small_blobs():
    img, _ = _scene(np.random.default_rng(1))
    _, blobs = segment(img, (50, 120, 50), (70, 255, 255), SegmentOptions(max_aspect=4.0))
    assert len(blobs) == 1  # the ellipse; the 200x4 px line fails the aspect filter
    (w, h) = sorted(blobs[0].rect_size)
    assert abs(h - 100) < 4 and abs(w - 60) < 4
    assert abs(blobs[0].rect_center[0] - 330) < 1.5 and abs(blobs[0].rect_center[1] - 250) < 1.5
    _, none = segment(img, (50, 120, 50), (70, 255, 255), SegmentOptions(min_area_px=20000))
    assert none == []
    # solidity: an L shape is rejected at 0.9, kept at 0.5
    m = np.zeros((100, 100), np.uint8)
    m[10:90, 10:30] = 255
    m[70:90, 10:90] = 255
    assert find_blobs(m, SegmentOptions(min_solidity=0.9)) == []
    assert len(find_blobs(m, SegmentOptions(min_solidity=0.5))) == 1


def test_clean_mask_open_close():
    m = np.zeros((50, 50), np.uint8)
    m[10:40, 10:40] = 255
    m[25, 25] = 0  # pin hole
    m[2, 2] = 255  # speck
    c = clean_mask(m, 3, 5)
    assert c[25, 25] == 255 and c[2, 2] == 0
    assert np.array_equal(clean_mask(m, 0, 0) > 0, m > 0)

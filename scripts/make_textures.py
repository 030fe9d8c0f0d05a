"""Regenerate the object texture images shipped in workcells/textures/.

Each texture keeps one hue (so HSV segmentation still finds the object) and varies saturation and
value with random shapes and text, which gives ORB many distinctive corners. Deterministic.
"""

from pathlib import Path

import cv2
import numpy as np

OUT = Path(__file__).resolve().parents[1] / "workcells/textures"


def texture(hue: int, seed: int, w: int = 320, h: int = 240) -> np.ndarray:
    rng = np.random.default_rng(seed)
    hsv = np.zeros((h, w, 3), np.uint8)
    hsv[..., 0] = hue
    hsv[..., 1] = 230
    hsv[..., 2] = 200
    img = hsv.copy()
    for _ in range(60):
        s, v = int(rng.integers(150, 256)), int(rng.integers(70, 256))
        c = (hue, s, v)
        kind = rng.integers(3)
        x, y = int(rng.integers(0, w)), int(rng.integers(0, h))
        if kind == 0:
            cv2.rectangle(img, (x, y), (x + int(rng.integers(8, 60)), y + int(rng.integers(8, 60))), c, -1)
        elif kind == 1:
            cv2.circle(img, (x, y), int(rng.integers(5, 30)), c, -1)
        else:
            pts = rng.integers(0, [w, h], size=(3, 2)).astype(np.int32)
            cv2.fillPoly(img, [pts], c)
    for k in range(4):
        txt = "".join(rng.choice(list("ABCDEFGHKMNPRSTXYZ2345789"), 4))
        cv2.putText(
            img,
            txt,
            (int(rng.integers(5, w - 120)), 40 + 55 * k),
            cv2.FONT_HERSHEY_SIMPLEX,
            1.3,
            (hue, 255, 60),
            3,
            cv2.LINE_AA,
        )
    cv2.rectangle(img, (0, 0), (w - 1, h - 1), (hue, 255, 90), 6)
    img[..., 0] = hue
    return cv2.cvtColor(img, cv2.COLOR_HSV2BGR)


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    for name, hue, seed in (("red_box", 0, 1), ("green_box", 60, 2), ("blue_box", 110, 3)):
        cv2.imwrite(str(OUT / f"{name}.png"), texture(hue, seed))
        print(OUT / f"{name}.png")

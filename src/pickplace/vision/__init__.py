"""Vision: colour segmentation, ORB + FLANN-LSH features, object pose detection from a stereo pair."""

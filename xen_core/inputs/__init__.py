"""The inputs every scorer reads: frames, videos, tracks, optical flow, disparity and the track front-end."""

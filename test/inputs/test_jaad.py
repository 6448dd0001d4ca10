"""The JAAD tracks reader (real data; skipped without ../shared/data)."""
import numpy as np

from xen_core.inputs.tracks.jaad import jaad_files, jaad_split, read_jaad, shifted


def test_jaad_split_and_phases(shared_data):
    root = shared_data / "jaad_tracks"
    files = jaad_files(root)
    assert len(files) >= 300
    path, size, fps = files["video_0001"]
    assert size == (1920, 1080) and fps == 30.0
    train = jaad_split(root, "train")
    assert not set(train) & set(jaad_split(root, "test"))
    clips = read_jaad(root, "train", phases=(0, 2), limit=2)
    name = train[0]
    a, b = clips[name], clips[f"{name}@2"]
    assert b.start == a.start + 2 and min(b.boxes) >= a.start + 2
    # at the 10 Hz model rate the phase-2 copy keeps other input frames than the original
    fa = [f for f, _ in a.iter_frames(30.0, 10.0)]
    fb = [f for f, _ in b.iter_frames(30.0, 10.0)]
    assert fa[:3] == [a.start, a.start + 3, a.start + 6] and fb[:3] == [a.start + 2, a.start + 5, a.start + 8]
    box = next(iter(next(iter(a.boxes.values())).values()))
    assert np.all((box > 0) & (box < 1))  # normalised by the size in the file name


def test_shifted_drops_earlier_boxes():
    from xen_core.inputs.tracks import TrackClip

    c = TrackClip("v", {1: {1: np.ones(4)}, 2: {1: np.ones(4)}, 5: {2: np.ones(4)}}, (10, 10), 30.0, first_image=1)
    s = shifted(c, 2, "v@2")
    assert sorted(s.boxes) == [5] and s.start == 3 and s.name == "v@2"

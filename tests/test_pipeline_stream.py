"""``Pipeline.stream``: the mesh half of one frame on a second thread while the next frame is detected
and cropped gives the results ``process`` gives, frame for frame, through a sensor dropout, a bad
frame and a stage that fails."""

from __future__ import annotations

import argparse
import dataclasses
import threading

import numpy as np
import pytest
import yaml

from edgemesh import EdgeMesh
from edgemesh.cli import run as run_cli
from edgemesh.modality import Modality
from edgemesh.runtime.pipeline import Pipeline
from edgemesh.runtime.results import read_jsonl
from pipeline_fixtures import fallback_config, replayed


def _config():
    config = fallback_config()  # the governor's actions would lag a frame in stream(): keep it out of the way
    return dataclasses.replace(config, budget=dataclasses.replace(config.budget, frame_budget_ms=1e9))


def _frames(recording):
    frames = replayed(recording, 24)
    for k in range(6, 12):  # LiDAR gone for six frames
        f = frames[k]
        stamps = {m: t for m, t in f.sensor_timestamps_s.items() if m is not Modality.LIDAR}
        frames[k] = dataclasses.replace(f, lidar_points=None, sensor_timestamps_s=stamps)
    frames[14] = dataclasses.replace(frames[14], rgb=np.zeros((7, 7), np.uint8))  # a malformed image
    return frames


def _comparable(result) -> dict:
    d = result.to_dict()
    d.pop("stage_times_ms")
    return d


def test_stream_gives_process_results_in_order(recording, graphs):
    frames = _frames(recording)
    straight = Pipeline(_config(), recording.calibration, graphs[0], body_model=graphs[1])
    streamed = Pipeline(_config(), recording.calibration, graphs[0], body_model=graphs[1])
    a = [straight.process(f) for f in frames]
    b = list(streamed.stream(iter(frames)))
    assert [r.frame_index for r in b] == list(range(len(frames)))
    assert any(r.skip_records for r in b) and sum(len(r.persons) for r in b) > 20  # the cases happened
    for x, y in zip(a, b):
        assert _comparable(x) == _comparable(y), x.frame_index
        assert set(y.stage_times_ms) == set(x.stage_times_ms)
    assert straight.finish().to_dict()["casualties"] == streamed.finish().to_dict()["casualties"]


def test_stream_runs_the_mesh_on_another_thread_and_survives_its_failure(recording, graphs, monkeypatch):
    p = Pipeline(_config(), recording.calibration, graphs[0], body_model=graphs[1])
    threads, calls = set(), {"n": 0}
    real = p.mesh.__class__.__call__

    def mesh(stage, *args, **kwargs):
        threads.add(threading.current_thread().name)
        calls["n"] += 1
        if calls["n"] == 5:
            raise RuntimeError("mesh stage broke")
        return real(stage, *args, **kwargs)

    monkeypatch.setattr(p.mesh.__class__, "__call__", mesh)
    results = list(p.stream(iter(replayed(recording, 12))))
    assert len(results) == 12 and threads and all(t.startswith("edgemesh-mesh") for t in threads)
    broken = [r for r in results if r.skipped]
    assert len(broken) == 1 and broken[0].skip_records[-1].stage == "mesh"
    assert "mesh stage broke" in broken[0].skip_records[-1].reason
    assert results[-1].persons and not results[-1].skipped  # the loop went on


def test_edgemesh_run_with_overlap_writes_what_it_writes_without(recording, graphs, tmp_path):
    parser = argparse.ArgumentParser()
    run_cli.add_parser(parser.add_subparsers())
    outputs = {}
    for overlap in (False, True):
        config = _config()
        config = dataclasses.replace(config, inference=dataclasses.replace(config.inference, overlap_frames=overlap))
        path = tmp_path / f"overlap_{overlap}.yaml"
        path.write_text(yaml.safe_dump(config.to_dict()))
        out = tmp_path / f"out_{overlap}"
        args = parser.parse_args(["run", "--config", str(path), "--input", str(recording.recording.path), "--models",
                                  str(graphs[0]), "--body-model", str(graphs[1]), "--out", str(out), "--overlay"])
        assert args.func(args) == 0
        outputs[overlap] = [_comparable(f) for f in read_jsonl(out / "frames.jsonl")]
        outputs[overlap].append({p.name: p.read_bytes() for p in (out / "overlays").glob("*.png")})
    assert len(outputs[True][-1]) == len(outputs[True]) - 1 == len(recording)  # each frame drawn over its own image
    assert outputs[True] == outputs[False]


def test_submit_returns_the_previous_frames_result_and_the_api_does_the_same(recording, graphs):
    frames = _frames(recording)[:10]
    straight = Pipeline(_config(), recording.calibration, graphs[0], body_model=graphs[1])
    expected = [_comparable(straight.process(f)) for f in frames]
    pushed = Pipeline(_config(), recording.calibration, graphs[0], body_model=graphs[1])
    assert pushed.flush() is None and pushed.submit(frames[0]) is None
    got = [pushed.submit(f) for f in frames[1:]]
    with pytest.raises(RuntimeError, match="flush"):
        pushed.process(frames[0])  # a frame is pending: process would race it
    assert len(pushed.finish().to_dict()["casualties"]) == len(straight.finish().to_dict()["casualties"])
    got.append(pushed.flush())
    assert pushed.flush() is None
    assert [_comparable(r) for r in got] == expected
    calib = recording.calibration
    arrays = dict(K_rgb=np.asarray(calib.K_rgb), rgb_size=calib.rgb_size, T_lidar_to_cam=np.asarray(calib.T_lidar_to_cam),
                  K_ir=np.asarray(calib.K_ir), ir_size=calib.ir_size, T_rgb_to_ir=np.asarray(calib.T_rgb_to_ir))
    api = EdgeMesh(arrays, config=_config(), models_dir=graphs[0], body_model=graphs[1])
    results = [api.submit(rgb=np.array(f.rgb), lidar=np.array(f.lidar_points), ir=np.array(f.ir),
                          timestamp_s=0.1 * i) for i, f in enumerate(recording)]
    results = results[1:] + [api.flush()]
    assert results[0] is not None and all(r is not None for r in results)
    assert [r.frame_index for r in results] == list(range(len(recording)))
    assert len(results[-1].persons) >= 2 and api.report().to_dict()["run"]["frames"] == len(recording)

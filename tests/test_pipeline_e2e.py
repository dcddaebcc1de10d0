"""The whole frame loop on a recording rendered by the synthetic world, with a model trained for
seconds and exported: people found, joints near the ground truth, a 20-frame LiDAR dropout,
the caller-box path, the numpy-only API and ``edgemesh run``.

Bounds, stated for a model trained for two tiny epochs on random crops (it has learned
almost nothing about pose): the pelvis within ``PELVIS_BOUND_M`` of the truth (the
translation comes from the crop geometry and the LiDAR depth, which work regardless) and the
mean joint error within ``MPJPE_BOUND_M`` (a near-mean pose on a lying casualty is ~0.7 m off).
"""

from __future__ import annotations

import argparse
import dataclasses
import json

import numpy as np
import yaml

from edgemesh import EdgeMesh
from edgemesh.cli import run as run_cli
from edgemesh.modality import Modality
from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.pipeline import Pipeline
from edgemesh.runtime.results import read_jsonl
from pipeline_fixtures import fallback_config, match_ground_truth, replay_index, replayed

PELVIS_BOUND_M = 0.5
MPJPE_BOUND_M = 1.0
ALL = (Modality.RGB, Modality.LIDAR, Modality.IR)


def pipeline(recording, graphs, config=None, **kw) -> Pipeline:
    return Pipeline(config or fallback_config(), recording.calibration, graphs[0], body_model=graphs[1], **kw)


def _errors(person, gt: dict) -> tuple[float, float]:
    truth = np.asarray(gt["joints_cam"])
    per_joint = np.linalg.norm(person.joints_cam - truth, axis=1)
    return float(per_joint[0]), float(per_joint.mean())


def _check_against_ground_truth(results, recording, frames) -> None:
    for result, i in zip(results, frames):
        if result.frame_index < 3:
            continue  # tracks confirm on their third match (tracker.min_hits)
        people = recording.ground_truth(i)["people"]
        found = match_ground_truth(result.persons, people)
        assert sorted(found) == [0, 1], f"frame {result.frame_index}: found {sorted(found)}"
        for gt in people:
            pelvis, mpjpe = _errors(found[gt["id"]], gt)
            assert pelvis < PELVIS_BOUND_M and mpjpe < MPJPE_BOUND_M, (result.frame_index, gt["id"], pelvis, mpjpe)


def test_end_to_end_finds_both_casualties_with_joints_near_the_truth(recording, graphs):
    p = pipeline(recording, graphs, return_vertices=True)
    results = [p.process(f) for f in recording]
    assert not any(r.skipped or r.skip_records for r in results)
    _check_against_ground_truth(results, recording, range(len(recording)))
    last = results[-1]
    assert {m for person in last.persons for m in person.modalities_used} == set(ALL)
    person = last.persons[0]
    assert person.vertices_cam.shape == (p.body.num_vertices, 3)
    assert set(last.stage_times_ms) >= {"validate", "depth", "detect", "track", "crop", "mesh", "decode",
                                        "alertness", "total"}
    report = p.finish()
    assert report.run["frames"] == len(recording) and len(report.casualties) >= 2
    assert all(c["label"] == "not_testable" for c in report.casualties)  # 0.6 s is too short to judge


def test_caller_boxes_take_the_place_of_the_detectors(recording, graphs):
    config = load_runtime_config("cpu-2core")
    config = dataclasses.replace(config, detector=dataclasses.replace(config.detector, kind="caller", fallbacks=()))
    p = pipeline(recording, graphs, config=config)
    assert p.detection.primary == "caller" and p.notes == []
    results = []
    for i, frame in enumerate(recording):
        boxes = [gt["rgb"]["box_xyxy"] for gt in recording.ground_truth(i)["people"]]
        results.append(p.process(frame, boxes=np.asarray(boxes)))
    _check_against_ground_truth(results, recording, range(len(recording)))
    assert all(len(r.persons) == 2 for r in results[2:])  # exactly the caller's two people


def test_lidar_gone_for_20_frames_and_back(recording, graphs):
    p = pipeline(recording, graphs)
    loads = p.mesh.pool.sessions_created
    frames = replayed(recording, 30)
    gone = range(5, 25)
    ids: dict[int, set[int]] = {0: set(), 1: set()}
    used: dict[str, set] = {"before": set(), "gone": set(), "after": set()}
    depth_sources: dict[int, set] = {}
    for k, frame in enumerate(frames):
        if k in gone:
            stamps = {m: t for m, t in frame.sensor_timestamps_s.items() if m is not Modality.LIDAR}
            frame = dataclasses.replace(frame, lidar_points=None, sensor_timestamps_s=stamps)
        result = p.process(frame)
        assert not result.skipped and result.skip_records == ()
        found = match_ground_truth(result.persons, recording.ground_truth(replay_index(k, len(recording)))["people"])
        if k >= 3:
            assert sorted(found) == [0, 1], k
        phase = "before" if k < 5 else "gone" if k in gone else "after"
        for gid, person in found.items():
            ids[gid].add(person.track_id)
            used[phase].add(person.modalities_used)
            depth_sources.setdefault(k, set()).add(person.depth_source)
            if k >= 3:
                truth = recording.ground_truth(replay_index(k, len(recording)))["people"][gid]["transl_cam"]
                # LiDAR: within PELVIS_BOUND_M; carried through the gap: 0.8 m at worst here (IR boxes jitter)
                assert abs(person.cam_t[2] - truth[2]) < PELVIS_BOUND_M + 0.5, (k, gid, person.depth_source)
    assert ids[0] != ids[1] and all(len(v) == 1 for v in ids.values()), ids  # one id each throughout
    assert depth_sources[4] == {"lidar"} and depth_sources[25] == {"lidar"}
    assert all(depth_sources[k] == {"carried"} for k in range(5, 10)), depth_sources  # the gap's first 5 frames
    assert used["before"] == used["after"] == {ALL}
    assert used["gone"] == {(Modality.RGB, Modality.IR)}
    assert p.mesh.pool.sessions_created == loads  # the graphs switched without a reload


def test_the_api_with_numpy_arrays_alone(recording, graphs):
    calib = recording.calibration
    arrays = dict(K_rgb=np.asarray(calib.K_rgb), rgb_size=calib.rgb_size, T_lidar_to_cam=np.asarray(calib.T_lidar_to_cam),
                  K_ir=np.asarray(calib.K_ir), ir_size=calib.ir_size, T_rgb_to_ir=np.asarray(calib.T_rgb_to_ir))
    mesh = EdgeMesh(arrays, config=fallback_config(), models_dir=graphs[0], body_model=graphs[1])
    for i in range(len(recording)):
        f = recording[i]
        result = mesh.process(rgb=np.array(f.rgb), lidar=np.array(f.lidar_points), ir=np.array(f.ir),
                              timestamp_s=0.1 * i)
    assert len(result.persons) >= 2 and all(p.joints_cam.shape == (24, 3) for p in result.persons)
    report = mesh.report().to_dict()
    assert report["run"]["frames"] == len(recording) and report["casualties"]
    json.dumps(report)  # plain JSON types


def test_edgemesh_run_writes_its_outputs_and_a_summary(recording, graphs, tmp_path, capsys):
    parser = argparse.ArgumentParser()
    run_cli.add_parser(parser.add_subparsers())
    out = tmp_path / "out"
    config = tmp_path / "fallbacks.yaml"
    config.write_text(yaml.safe_dump(fallback_config().to_dict()))
    args = parser.parse_args(["run", "--rgb", "--lidar", "--config", str(config), "--input",
                              str(recording.recording.path), "--models", str(graphs[0]), "--body-model",
                              str(graphs[1]), "--out", str(out), "--overlay", "--video", "--max-frames", "5"])
    assert args.func(args) == 0
    text = capsys.readouterr().out
    assert "5 frames, 0 skipped" in text and "casualties:" in text and "mean time per stage" in text
    frames = list(read_jsonl(out / "frames.jsonl"))
    assert [f.frame_index for f in frames] == list(range(5))
    assert all(set(f.modalities_present) == {Modality.RGB, Modality.LIDAR} for f in frames)  # --ir not given
    assert all(p.vertices_cam is None for f in frames for p in f.persons)  # only with --vertices
    assert len(list((out / "overlays").glob("*.png"))) == 5 and (out / "overlay.mp4").stat().st_size > 0
    csv_lines = (out / "triage.csv").read_text().splitlines()
    assert csv_lines[0].startswith("track_id,first_seen_s") and len(csv_lines) >= 2
    assert (out / "alertness_timeline.png").is_file() and (out / "triage.json").is_file()

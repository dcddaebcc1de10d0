"""Config section ``mesh``: when a person's crop counts as usable, how LiDAR refines depth and a lying root."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from edgemesh.runtime.schema import param


@dataclass(frozen=True)
class MeshParams:
    min_box_side_px: float = param(
        8.0, "a person box with a shorter longest side gives no crop in that camera: lower fits far people "
             "from a handful of pixels", lo=1.0)
    min_lidar_valid_pixels: int = param(
        8, "a LiDAR crop with fewer returns counts as absent (the graph without LiDAR runs): higher trusts "
           "only well-covered people", lo=1)
    lidar_refine_weight: float = param(
        1.0, "how far the person's LiDAR depth moves the mesh along its viewing ray: 0 keeps the image "
             "estimate, 1 takes LiDAR's depth", lo=0.0, hi=1.0)
    lidar_surface_offset_m: float = param(
        0.1, "the body's centre lies this far behind its LiDAR returns (the scanner sees the near surface)",
        lo=0.0, hi=1.0)
    lidar_refine_max_ratio: float = param(
        3.0, "a LiDAR depth further than this factor from the image estimate belongs to something else "
             "(an occluder): no refinement", lo=1.0, lo_open=True)
    max_image_depth_m: float = param(
        40.0, "an image-only depth beyond this is implausible for the rig: LiDAR's depth then wins whatever "
              "the ratio; without LiDAR the body goes to the depth at which its size spans its box "
              "(decode.size_fallback; also when the image depth is off that by more than "
              "lidar_refine_max_ratio), or is pulled in to this depth along its ray", lo=1.0)
    lidar_depth_carry_s: float = param(
        3.0, "for this long after a track's last LiDAR-refined depth, a frame without LiDAR for that person "
             "takes that depth scaled by the change in box size (edgemesh.track.depth_memory) instead of the "
             "image-only estimate: 0 turns it off", lo=0.0)
    depth_without_lidar: Literal["size", "model"] = param(
        "size", "a person with neither LiDAR nor a carried depth: 'size' places the body where its joint "
                "extent spans its box (robust while the mesh model's camera is weak; too far for a body "
                "foreshortened along the view), 'model' keeps the graph's weak-perspective camera and uses "
                "the size depth only when that is implausible")
    box_core_fraction: float = param(
        0.5, "central fraction of a box whose LiDAR returns give its depth when no LiDAR cluster matched: "
             "lower avoids the background, finds fewer returns", lo=0.05, hi=1.0)
    box_min_returns: int = param(
        3, "fewest returns in a box's core to trust their median depth (else the cluster's or a guess)", lo=1)
    box_far_cluster_share: float = param(
        0.4, "a box core's returns split at depth gaps over box_cluster_gap_m; the farthest part holding this "
             "share gives the depth (an occluder in front holds the rest): lower recovers more hidden people, "
             "takes the background behind thin ones more often; 1 keeps the plain median", lo=0.05, hi=1.0)
    box_cluster_gap_m: float = param(
        0.75, "depth gap that splits a box core's returns into surfaces (person, occluder, background)", lo=0.05)
    box_surface_ring: float = param(
        0.25, "a surface in a box core with as many returns above the ground in a ring this share of the box's "
              "size wide around the box, at its depth, is an occluder's or the background's, not the person's "
              "(edgemesh.runtime.stages.box_surfaces): 0 turns the check off", lo=0.0)
    ground_contact: bool = param(
        True, "a person whose box core holds too few LiDAR returns (a far sitting body between two beams) takes "
              "the depth where the ray through its box's bottom centre meets the ground the LiDAR sees beside it "
              "(edgemesh.runtime.stages.ground_contact); off: the track's carried depth or the body's size")
    ground_contact_window_px: float = param(
        48.0, "the ground returns in the box's columns widened by this either side give the ground's level "
              "there: higher steadies it, lower follows uneven ground", lo=0.0)
    ground_contact_min_returns: int = param(
        12, "fewest ground returns beside the box to trust their level", lo=1)
    root_flip_max_turn_deg: float = param(
        90.0, "a track's root (heading) turning more than this since its last accepted frame is held back as a "
              "flipped heading bin (edgemesh.track.root_guard): lower holds more real turns; 0 turns the guard off",
        lo=0.0, hi=180.0)
    root_flip_confirm_frames: int = param(
        3, "frames in a row a turned heading must hold before the track accepts it: higher holds flips longer, "
           "and real turns too", lo=1)
    lidar_root: bool = param(
        False, "turn a lying body's root onto the direction over the ground of its LiDAR returns "
               "(edgemesh.runtime.stages.lidar_root): the mesh model reads that direction poorly at a distance")
    lidar_root_min_returns: int = param(
        6, "fewest of a person's returns above the ground to read a direction from: higher leaves more far "
           "bodies to the graph", lo=3)
    lidar_root_min_length_m: float = param(
        0.5, "the returns must span this along their direction (a lying adult ~1.7 m): higher leaves partly "
             "hidden bodies to the graph", lo=0.1)
    lidar_root_min_elongation: float = param(
        1.5, "their spread along the direction over that across it: lower trusts rounder clouds", lo=1.0)
    lidar_root_max_height_m: float = param(
        0.7, "the returns' 90th-percentile height above the ground must stay below this (a lying body's ~0.3-0.45 m, "
             "a sitting one's ~0.7): higher lets sitting bodies with their legs out through, lower drops lying "
             "bodies with someone beside them", lo=0.1)
    lidar_root_clearance_m: float = param(
        0.05, "returns lower than this above the local ground are ground", lo=0.0)
    lidar_root_depth_window_m: float = param(
        1.2, "returns farther than this in depth from the person's are someone or something else", lo=0.1)
    lidar_root_sigma_deg: float = param(
        30.0, "with graphs that give their root bins' posterior: each bin weighed by how far its long axis lies "
              "from the LiDAR's direction (a Gaussian of this width) before the bin of least expected error is "
              "taken, then turned onto it; 0 turns the graph's own root", lo=0.0)
    lidar_root_decision: Literal["end", "bin"] = param(
        "end", "with that weighed posterior: 'end' keeps the graph's root and turns it onto the end of the "
               "direction that holds more of the posterior (the head end), 'bin' takes the bin of least expected "
               "error under it (its own roll too)")
    lidar_root_max_tilt_deg: float = param(
        30.0, "only a root whose long axis the graph put within this of the ground (lying) is turned",
        lo=0.0, hi=90.0)

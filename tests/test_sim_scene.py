"""The task scene of paper 1 (repro.sim.scene): exact obstacle distances, dimensions, pokes."""

from __future__ import annotations

import numpy as np
import pytest

from repro.sim.scene import TaskScene, poke_errors

SCENE = TaskScene()


def test_obstacle_signed_distance_is_exact():
    top = SCENE.obstacle_top_z
    ox, oy = SCENE.obstacle_xy
    r_top, r_bottom = SCENE.obstacle_radii[-1], SCENE.obstacle_radii[0]
    pts = np.array(
        [
            [ox, oy, top + 0.03],  # above the top face
            [ox + r_bottom + 0.02, oy, SCENE.table_top_z + 0.01],  # beside the bottom
            [ox, oy, top - 0.01],  # inside, 1 cm under the top
            [ox + r_top + 0.03, oy, top + 0.04],
        ]
    )  # off the top edge: 3-4-5
    d = SCENE.obstacle_signed_distance(pts)
    np.testing.assert_allclose(d, [0.03, 0.02, -0.01, 0.05], atol=1e-12)
    # Brute force over a dense sampling of the surface agrees for outside points.
    rng = np.random.default_rng(5)
    q = np.c_[
        ox + rng.uniform(-0.2, 0.2, 50),
        oy + rng.uniform(-0.2, 0.2, 50),
        rng.uniform(top + 0.001, top + 0.1, 50),
    ]
    surface = []
    for r, z0, z1 in SCENE.cylinders():
        th, zz = np.meshgrid(np.linspace(0, 2 * np.pi, 180), np.linspace(z0, z1, 20))
        surface.append(np.c_[ox + r * np.cos(th.ravel()), oy + r * np.sin(th.ravel()), zz.ravel()])
        rr, th = np.meshgrid(np.linspace(0, r, 30), np.linspace(0, 2 * np.pi, 180))
        surface.append(
            np.c_[ox + (rr * np.cos(th)).ravel(), oy + (rr * np.sin(th)).ravel(), np.full(rr.size, z1)]
        )
    surface = np.vstack(surface)
    brute = np.linalg.norm(q[:, None] - surface[None], axis=2).min(axis=1)
    np.testing.assert_allclose(SCENE.obstacle_signed_distance(q), brute, atol=2e-3)


def test_scene_dimensions_are_consistent():
    c = SCENE.circle_centers
    assert set(c) == {"A", "B", "C"}
    for centre in c.values():
        assert centre[2] == SCENE.table_top_z
        assert np.hypot(*(centre[:2] - SCENE.obstacle_xy)) == pytest.approx(SCENE.circle_ring_radius)
    assert SCENE.obstacle_top_z == pytest.approx(SCENE.table_top_z + 0.15)
    with pytest.raises(ValueError, match="circle_ring_radius"):
        TaskScene(circle_ring_radius=0.05)
    with pytest.raises(ValueError, match="obstacle_radii"):
        TaskScene(obstacle_radii=(0.04,), obstacle_heights=(0.05, 0.05))


def test_poke_errors_respects_the_task_order():
    c = SCENE.circle_centers
    good = np.array(
        [SCENE.rest_position, c["A"] + [0.003, 0, 0], c["B"], c["C"] + [0, 0, 0.004], SCENE.rest_position]
    )
    pe = poke_errors(good, SCENE)
    assert list(pe.circle) == ["A", "B", "C"]
    np.testing.assert_allclose(pe.distance_m, [0.003, 0.0, 0.004], atol=1e-12)
    assert list(pe["sample"]) == [1, 2, 3]
    wrong_order = np.array([SCENE.rest_position, c["C"], c["B"], c["A"], SCENE.rest_position])
    assert poke_errors(wrong_order, SCENE).distance_m.max() > 0.1


def test_bad_input_is_rejected():
    with pytest.raises(ValueError, match="tip_path"):
        poke_errors(np.zeros((10, 2)))

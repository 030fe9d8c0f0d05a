"""The simulated cell the servo loop runs in: the true geometry, rendered at the arm's joints.

The simulator side only: the workcell's stereo rig at its true pose (``workcell.T_base_cam``), the
obstacles, a scene of the workcell's objects (:func:`pickplace.sim.scene.sample_scene`) and the board on
the tool posed by forward kinematics. The robot's links are not drawn (the renderer does not draw them).
The loop sees only the images; the truth is used for the reported errors.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.errors import InputError
from pickplace.geometry import as_transform, invert, make_T, rotation_angle, rpy_to_R
from pickplace.grasp import Grasp, grasp_candidates
from pickplace.sim.common import require_rig, scaled_rig
from pickplace.sim.render import Renderer, RenderOptions
from pickplace.sim.scene import Scene, SceneSimOptions, sample_scene, scene_prims
from pickplace.sim.stereo import board_prim, view_ok
from pickplace.workcell import Marker, ObjectSpec, Workcell

__all__ = ["ServoWorld", "top_grasps", "goal_pose", "choose_grasp", "sample_start", "start_near"]


def top_grasps(workcell: Workcell, spec: ObjectSpec) -> list[Grasp]:
    """The top grasps of an object (:func:`pickplace.grasp.grasp_candidates`); InputError naming
    `target` when it has none.
    """
    g = [c for c in grasp_candidates(spec, workcell.gripper) if c.kind == "top"]
    if not g:
        raise InputError(f"`target` '{spec.name}': no top grasp fits the gripper (the servo goal is one)")
    return g


def goal_pose(T_base_obj: ArrayLike, grasp: Grasp, standoff_m: float) -> NDArray[np.float64]:
    """The servo goal ``T_base_goal``: the grasp's tool pose backed off ``standoff_m`` along the tool's
    -z (over the grasp).
    """
    T = as_transform(T_base_obj, "T_base_obj") @ grasp.T_obj_tool
    return T @ make_T(None, [0.0, 0.0, -standoff_m])


def choose_grasp(grasps: list[Grasp], T_base_obj: NDArray, T_base_tool: NDArray) -> Grasp:
    """The grasp whose tool orientation is nearest the tool's present one."""
    return min(
        grasps, key=lambda g: rotation_angle((T_base_obj @ g.T_obj_tool)[:3, :3].T @ T_base_tool[:3, :3])
    )


class ServoWorld:
    """Renders the cell at joint configurations (true geometry).

    Parameters
    ----------
    workcell : Workcell
        Its rig (true pose ``T_base_cam``), obstacles and objects.
    marker : Marker
        The board on the tool that is drawn.
    seed : int
        Scene layout and image noise.
    image_scale : float
        Render the rig scaled by this factor.
    render : RenderOptions, optional
    """

    def __init__(
        self,
        workcell: Workcell,
        marker: Marker,
        seed: int = 0,
        image_scale: float = 1.0,
        render: RenderOptions | None = None,
    ) -> None:
        self.workcell = workcell
        self.marker = marker
        self.seed = int(seed)
        self.rig = scaled_rig(require_rig(workcell, "servo"), image_scale)
        self.render_options = render or RenderOptions()
        s = self.render_options.supersample
        self.renderers = (Renderer(self.rig.left, s), Renderer(self.rig.right, s))
        self.scene: Scene = sample_scene(workcell, np.random.default_rng(seed), SceneSimOptions())
        self._prims = scene_prims(workcell, self.scene)
        self.T_cam_base = invert(workcell.T_base_cam)

    def T_base_obj(self, name: str) -> NDArray[np.float64]:
        """The true pose of a placed object."""
        for o in self.scene.objects:
            if o.name == name:
                return o.T_base_obj.copy()
        raise InputError(f"`target` '{name}': not in the scene")

    def board_visible(self, q: NDArray, margin_px: float = 20.0) -> bool:
        """The tool's board wholly inside both images, printed face towards both cameras."""
        T_cam_board = self.T_cam_base @ self.workcell.robot.fk_tool(q) @ self.marker.T_tool_board
        return view_ok(self.rig, self.marker, T_cam_board, margin_px, 70.0)

    def target_hidden(self, q: NDArray, name: str) -> bool:
        """The tool's board (its outline with margin) overlaps the object's outline in either image
        (bounding boxes of both projected: a conservative test).
        """
        import cv2

        from pickplace.sim.common import board_outline

        o = next(p for p in self.scene.objects if p.name == name)
        if o.shape == "box":
            h = np.asarray(o.size, float) / 2
        else:
            h = np.array([o.size[0], o.size[0], o.size[1] / 2])
        corners = np.array([[x, y, z] for x in (-h[0], h[0]) for y in (-h[1], h[1]) for z in (-h[2], h[2])])
        p_obj = corners @ o.T_base_obj[:3, :3].T + o.T_base_obj[:3, 3]
        T_base_board = self.workcell.robot.fk_tool(q) @ self.marker.T_tool_board
        out = board_outline(self.marker, 4, with_margin=True)
        p_board = out @ T_base_board[:3, :3].T + T_base_board[:3, 3]
        for cam, T in (
            (self.rig.left, self.T_cam_base),
            (self.rig.right, self.rig.T_right_left @ self.T_cam_base),
        ):
            hulls = []
            for p in (p_obj, p_board):
                pc = p @ T[:3, :3].T + T[:3, 3]
                uv = cam.project(pc).astype(np.float32)
                hulls.append(cv2.convexHull(uv.reshape(-1, 1, 2)))
            area, _ = cv2.intersectConvexConvex(hulls[0], hulls[1])
            if area > 0:
                return True
        return False

    def images(self, q: ArrayLike, step: int) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
        """The left and right images (BGR) with the arm at ``q`` (noise seeded by the step)."""
        T_base_board = self.workcell.robot.fk_tool(q) @ self.marker.T_tool_board
        prims = [*self._prims, board_prim(self.marker, T_base_board)]
        T_rl = self.rig.T_right_left
        out = []
        for k, (r, T) in enumerate(
            ((self.renderers[0], self.T_cam_base), (self.renderers[1], T_rl @ self.T_cam_base))
        ):
            out.append(r.render(prims, T, self.render_options, np.random.default_rng([self.seed, step, k])))
        return out[0], out[1]


def _ik_free(wc: Workcell, T: NDArray, q_seed: NDArray) -> NDArray | None:
    from pickplace.ik.numerical import solve_ik

    r = solve_ik(wc.robot, T, q_seed=q_seed)
    return r.q if r.success else None


def sample_start(
    world: ServoWorld,
    rng: np.random.Generator,
    height_m: tuple[float, float] = (0.15, 0.35),
    max_tilt_deg: float = 15.0,
    max_attempts: int = 200,
    target: str | None = None,
) -> NDArray[np.float64]:
    """A random collision-free start with the tool above the table region (``height_m`` above its top),
    pointing down within ``max_tilt_deg``, any turn about its axis, its board seen by both cameras (and,
    given a ``target``, not hiding it: the loop needs one sight of the target to start).
    """
    wc = world.workcell
    (x0, x1), (y0, y1), z_top = wc.table.x_range, wc.table.y_range, wc.table.z_top
    down = rpy_to_R([np.pi, 0.0, 0.0])
    for _ in range(max_attempts):
        p = [rng.uniform(x0, x1), rng.uniform(y0, y1), z_top + rng.uniform(*height_m)]
        tilt = np.radians(max_tilt_deg) * np.sqrt(rng.uniform())
        az = rng.uniform(0, 2 * np.pi)
        R = rpy_to_R([0.0, 0.0, rng.uniform(-np.pi, np.pi)]) @ down
        R = rpy_to_R([tilt * np.cos(az), tilt * np.sin(az), 0.0]) @ R
        q = _ik_free(wc, make_T(R, p), wc.home)
        if q is not None and world.board_visible(q):
            if target is None or not world.target_hidden(q, target):
                return q
    raise InputError(f"workcell {wc.name}: no start above the table shows the tool's board to both cameras")


def start_near(
    world: ServoWorld, T_goal: NDArray, offset_m: ArrayLike = (0.02, -0.015, 0.03), yaw_deg: float = 5.0
) -> NDArray[np.float64]:
    """A start near the goal: the goal pose moved by ``offset_m`` (base frame) and turned by ``yaw_deg``
    about its approach axis.
    """
    wc = world.workcell
    T = make_T(
        T_goal[:3, :3] @ rpy_to_R([0.0, 0.0, np.radians(yaw_deg)]),
        T_goal[:3, 3] + np.asarray(offset_m, float),
    )
    q = _ik_free(wc, T, wc.home)
    if q is None or not world.board_visible(q):
        raise InputError(f"workcell {wc.name}: no start near the goal shows the tool's board to both cameras")
    return q

"""The whole analysis of one arm, as a sequence of things to display.

:func:`arm_report` is what the book's "analyse your own arm" chapter runs: give it a robot
file (a shipped name or a path) and display what it yields, in order: the robot's
description and DH table, a 3D view with a joint slider, the factored determinant, the
singularity classes with their solutions, the numeric checks with one 3D view that steps
through a checked configuration of each class, and a map of the determinant over two joints
with its exact zero curves (2D: only two 3D scenes per arm, so that a page with several arms
stays within a browser's WebGL contexts).

Joint angles are radians inside, degrees in what is shown (always labelled).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import sympy as sp
from IPython.display import Markdown

from ..robot import Robot, load_robot
from ..singularities import SingularityAnalysis, analyse
from ..singularities.notation import abbreviated
from ..singularities.parameters import with_symbolic_parameters
from ..viz import arm_slider_figure, configurations_figure, determinant_map_figure
from ..zerosets import zero_curves
from .tables import dh_table

__all__ = ["arm_report", "surface_angles", "determinant_unit"]


def surface_angles(robot: Robot, analysis: SingularityAnalysis) -> tuple[str, str, dict]:
    """The two joints to plot the determinant over, and values (deg) for the others.

    The two are the first two joints that occur in a factor of two or more variables
    (joints 2 and 3 for the arms of the book); the other joints of the determinant are fixed
    at 30 degrees, away from the usual singular values 0 and 180.
    """
    names = robot.joint_names
    present = sorted({names.index(str(v)) for f in analysis.factors for v in f.variables})
    revolute = [k for k, joint in enumerate(robot.joints) if joint.revolute]
    pair = None
    for factor in analysis.factors:
        if len(factor.variables) >= 2:
            pair = sorted(names.index(str(v)) for v in factor.variables)[:2]
            break
    if pair is None:  # one-variable factors only: that joint and the nearest revolute one
        pair = [k for k in present if k in revolute][:2]
        for k in revolute:
            if len(pair) >= 2:
                break
            if k not in pair:
                pair = sorted(pair + [k])
    x, y = names[pair[0]], names[pair[1]]
    fixed = {names[k]: 30.0 for k in present if names[k] not in (x, y)}
    return x, y, fixed


def arm_report(robot_file: str | Path | Robot) -> Iterator[object]:
    """Yield the analysis of ``robot_file`` piece by piece, for ``IPython.display.display``.

    Everything shown is computed: nothing depends on the arm being one of the shipped ones.
    Works for any number of joints; when the task matrix is not square (a 7-joint arm) it
    gets its table, view and the summary of its minors.
    """
    robot = robot_file if isinstance(robot_file, Robot) else load_robot(robot_file)
    wrist = ("a spherical wrist (centre: origin of frame "
             f"{robot.wrist_center_frame})" if robot.has_spherical_wrist
             else "no spherical wrist")
    yield Markdown(f"### {robot.name}\n\n{robot.n} joints, {robot.convention} DH, {wrist}.  \n"
                   f"Source: {robot.source or 'not given'}")
    yield Markdown(dh_table(robot))
    start = np.clip(np.deg2rad([0, -60, 90, -30, 60, 0, 0][: robot.n]), robot.limits[:, 0],
                    robot.limits[:, 1])
    lower, upper = np.rad2deg(robot.limits[1])
    yield arm_slider_figure(robot, start, joint=2,
                            values_deg=np.linspace(max(lower, -180), min(upper, 180), 19).round(1),
                            title=f"{robot.name}: joint 2 on the slider")
    analysis = analyse(robot)
    if robot.n == 6 and len(analysis.task) == 6:  # the determinant in DH symbols too
        analysis = with_symbolic_parameters(analysis, "symbolic")
    rows, size = len(analysis.task), min(len(analysis.task), robot.n)
    task = ", ".join(f"$v_{n[1]}$" if n[0] == "v" else f"$\\omega_{n[1]}$"
                     for n in analysis.task)
    yield Markdown(f"Task rows of $J$: {task} (the rows that are not identically zero), "
                   f"so the task matrix is ${rows} \\times {robot.n}$.")
    if analysis.determinant is None:
        conditions = "\n".join(f"- {c.condition}" for c in analysis.conditions or [])
        alone = ", ".join(f"${sp.latex(f.expression)} = 0$" for f in analysis.factors)
        shape = ("The arm is redundant" if robot.n > rows else
                 "The arm has fewer joints than task rows")
        yield Markdown(f"{shape}: the task matrix loses rank where all {len(analysis.minors)} "
                       f"${size} \\times {size}$ minors vanish. Singular on its own: "
                       + (alone or "none") + ". Singular together:\n\n"
                       + (conditions or "none"))
        return
    symbolic = analysis.symbolic  # det J in DH symbols (dhkin.singularities.parameters)
    if symbolic is None:  # a task of other than six rows: the determinant with its numbers
        lines = [f"$$\\det J = {sp.latex(analysis.determinant)}$$"]
    else:
        lines = [f"$$\\det J = {symbolic.factored_latex}$$", f"with {symbolic.values_latex()}."]
    if analysis.blocks and symbolic is not None:
        lines += [f"Blocks: $\\det J_{{11}} = {abbreviated(symbolic.blocks['det_J11'], True)}$ "
                  f"and $\\det J_{{22}} = {abbreviated(symbolic.blocks['det_J22'], True)}$ "
                  "(at the wrist centre $J_{12} = 0$)."]
    lines.append(f"\n(computed exactly in {analysis.seconds_exact:.2f} s)")
    yield Markdown("\n".join(lines))
    rows = ["| factor | class | what happens | solutions (deg) | checked: max $\\sigma_{min}$ "
            "| rank drop |", "|---|---|---|---|---|---|"]
    for factor in analysis.factors:
        if not factor.variables:
            continue
        solutions = "; ".join(f"${sp.latex(sp.Symbol(k))}$ = " + ", ".join(f"{v:.2f}" for v in vs)
                              for k, vs in factor.solutions_deg.items()) or "curves (see below)"
        check = factor.verification
        rows.append(f"| ${sp.latex(factor.expression)} = 0$ | {factor.kind} | "
                    f"{factor.description} | {solutions} | "
                    f"{check.max_sigma_min:.1e} | {check.rank_drop} |" if check else
                    f"| ${sp.latex(factor.expression)}$ | {factor.kind} | "
                    f"{factor.description} | {solutions} | - | - |")
    yield Markdown("\n".join(rows))
    # One 3D scene for all the checked configurations (a page keeps about 16 WebGL contexts)
    checked = [(f"{factor.kind}: q = ("
                + ", ".join(f"{v:.1f}" for v in factor.verification.configuration_deg) + ") deg",
                np.deg2rad(factor.verification.configuration_deg))
               for factor in analysis.factors if factor.verification is not None]
    if checked:
        yield configurations_figure(robot, checked, height=480, prefix="singular: ",
                                    title=f"{robot.name}: one checked configuration of each "
                                          "singular factor")
    x, y, fixed = surface_angles(robot, analysis)
    curves = zero_curves(robot, analysis.factors, x, y, fixed_deg=fixed)
    fixed_text = ", ".join(f"{k} = {v:g}°" for k, v in fixed.items()) or "none"
    yield determinant_map_figure(analysis.determinant, x, y, fixed_deg=fixed, curves=curves,
                                 step_deg=4.0, unit=determinant_unit(robot, analysis.task),
                                 title=f"det J of {robot.name} (other joints: {fixed_text})")


def determinant_unit(robot: Robot, task) -> str:
    """The unit of the determinant of the square task matrix of ``robot`` for ``task``.

    A revolute column of J has metres in its linear rows (m/rad) and pure numbers in its
    angular rows; a prismatic column has pure numbers in its linear rows and zeros in its
    angular ones. Every non-zero term of the determinant therefore pairs each prismatic
    column with a linear row, and the unit is m^(linear rows - prismatic joints).

    >>> from dhkin import load_robot
    >>> determinant_unit(load_robot("ur5"), ("vx", "vy", "vz", "wx", "wy", "wz"))
    'm³'
    >>> determinant_unit(load_robot("planar3r"), ("vx", "vy", "wz"))
    'm²'
    """
    power = sum(name.startswith("v") for name in task) - sum(
        not joint.revolute for joint in robot.joints)
    return {0: "1 (no unit)", 1: "m"}.get(power, f"m{str(power).translate(_SUPERSCRIPTS)}")


_SUPERSCRIPTS = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")

"""OpenSim 4.6 (PyPI `opensim`) on the Rajagopal walking pipeline with its assembler run to
convergence, and how much its default-accuracy marker placement moves under input changes
below the data's printed digits. Written for this project; see README.md beside it.

Usage: make_rajagopal_converged.py PIPELINE_DIR OUTDIR
  PIPELINE_DIR: tests/reference/opensim-models/rajagopal2016/pipeline_walk (its osim46/ holds
  OpenSim's scaled model, which the marker placement starts from, as the pipeline does).

Writes, in OUTDIR:
  placement_markerset.xml  the placed marker set (MarkerPlacer steps, assembler accuracy 1e-10)
  placement_pose.mot       its static pose (radians)
  ik_walk.mot              IK with IK/ik_setup_walk.xml at accuracy 1e-10 on that placed model
  id_walk.sto              ID with ID/id_setup_walk.xml (6 Hz, as rajagopal_pipeline.py) on that IK
  placement_sensitivity.csv  the placement at OpenSim's default accuracy (1e-4) after small
                           perturbations of the trial's markers or of the starting pose
"""
import math
import os
import sys

import numpy as np
import opensim as osim

ACCURACY = 1e-10
pipeline, out = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
os.makedirs(out, exist_ok=True)
scale_dir = os.path.join(pipeline, 'Scale')
os.chdir(scale_dir)
scale_tool = osim.ScaleTool('scale_setup_walk.xml')  # kept alive: the placer is a reference into it
placer = scale_tool.getMarkerPlacer()
trial = os.path.join(scale_dir, placer.getStaticPoseFileName())
t0, t1 = placer.getTimeRange().get(0), placer.getTimeRange().get(1)
tasks = placer.getIKTaskSet()
for i in range(tasks.getSize()):
    if tasks.get(i).getConcreteClassName() == 'IKCoordinateTask' and tasks.get(i).getApply():
        sys.exit('this script reproduces marker tasks only; the setup has a coordinate task')

model = osim.Model(os.path.join(pipeline, 'osim46', 'subject_scaleOnly_walk.osim'))
averaged = osim.MarkerData(trial)
averaged.averageFrames(placer.getMaxMarkerMovement(), t0, t1)
averaged.convertToUnits(model.getLengthUnits())
model.deleteUnusedMarkers(averaged.getMarkerNames())
model.initSystem()
weights = osim.SetMarkerWeights()
tasks.createMarkerWeightSet(weights)

# The IK targets as the MarkerPlacer forms them: the trial's rows in the time range averaged.
table = osim.TimeSeriesTableVec3(trial)
units = table.getTableMetaDataAsString('Units')
row = table.averageRow(t0, t1)
labels = list(table.getColumnLabels())


def reference(offsets=None):
    """The MarkersReference of the averaged row, each marker moved by offsets[i] (m) if given."""
    one = osim.TimeSeriesTableVec3()
    one.setColumnLabels(table.getColumnLabels())
    r = osim.RowVectorVec3(len(labels))
    to_file = model.getLengthUnits().convertTo(osim.Units(units))
    for i in range(len(labels)):
        d = offsets[i] * to_file if offsets is not None else np.zeros(3)
        r[i] = osim.Vec3(row[i][0] + d[0], row[i][1] + d[1], row[i][2] + d[2])
    one.appendRow(t0, r)
    one.addTableMetaDataString('Units', units)
    return osim.MarkersReference(one, weights, model.getLengthUnits())


frame = averaged.getFrame(0)
coordinates = model.getCoordinateSet()


def place(accuracy, q_offset=None, marker_offsets=None):
    """The MarkerPlacer's assembly from the default pose; returns (q, {marker: location in its frame})."""
    state = model.initSystem()
    state.setTime(t0)
    if q_offset is not None:
        q = state.getQ().to_numpy() + q_offset
        v = osim.Vector(int(q.size), 0.0)
        for i in range(q.size):
            v.set(i, float(q[i]))
        state.setQ(v)
    solver = osim.InverseKinematicsSolver(model, reference(marker_offsets), osim.SimTKArrayCoordinateReference(), math.inf)
    solver.setAccuracy(accuracy)
    solver.assemble(state)
    model.realizePosition(state)
    q = np.array([coordinates.get(i).getValue(state) for i in range(coordinates.getSize())])
    placed = {}
    markers = model.getMarkerSet()
    for i in range(markers.getSize()):
        m = markers.get(i)
        k = averaged.getMarkerIndex(m.getName())
        if m.get_fixed() or k < 0:
            continue
        p = frame.getMarker(k)
        if math.isnan(p[0]):
            continue
        v = model.getGround().findStationLocationInAnotherFrame(state, p, m.getParentFrame())
        placed[m.getName()] = np.array([v[0], v[1], v[2]])
    return q, placed


def write_mot(path, name, columns, times, rows):
    with open(path, 'w') as f:
        f.write('%s\nversion=1\nnRows=%d\nnColumns=%d\ninDegrees=no\nendheader\n' % (name, len(times), len(columns) + 1))
        f.write('\t'.join(['time'] + columns) + '\n')
        for t, r in zip(times, rows):
            f.write('\t'.join(['%.8f' % t] + ['%.17g' % x for x in r]) + '\n')


# Sensitivity of OpenSim's default placement (accuracy 1e-4, what ScaleTool uses), before the
# converged placement below moves the model's markers.
q0, placed0 = place(1e-4)
with open(os.path.join(pipeline, 'osim46', 'scale_output_walk.mot')) as f:  # the ScaleTool's own pose
    text = f.read().split('endheader')[1].split()
n = len(text) // 2
tool_pose = {h.split('/')[-2]: float(v) for h, v in zip(text[:n], text[n:]) if h.endswith('/value')}
print('default-accuracy placement against the ScaleTool pose: worst %.3g' %
      max(abs(q0[i] - tool_pose[coordinates.get(i).getName()]) for i in range(coordinates.getSize())))
with open(os.path.join(out, 'placement_sensitivity.csv'), 'w') as f:
    f.write('perturbed,size,seed,pose_max_change_deg,placed_median_change_mm,placed_max_change_mm\n')
    for kind, size in (('markers_m', 1e-8), ('markers_m', 1e-7), ('start_pose_rad', 1e-10), ('start_pose_rad', 1e-8)):
        for seed in (1, 2, 3, 4):
            rng = np.random.default_rng(seed)
            if kind == 'markers_m':
                qk, pk = place(1e-4, marker_offsets=size * rng.standard_normal((len(labels), 3)))
            else:
                qk, pk = place(1e-4, q_offset=size * rng.standard_normal(q0.size))
            d = sorted(np.linalg.norm(pk[k] - placed0[k]) * 1e3 for k in placed0)
            f.write('%s,%g,%d,%.6g,%.6g,%.6g\n' % (kind, size, seed, math.degrees(np.abs(qk - q0).max()), d[len(d) // 2], d[-1]))
# Converged placement: the marker set and pose.
q, placed = place(ACCURACY)
markers = model.updMarkerSet()
for name, loc in placed.items():
    markers.get(name).set_location(osim.Vec3(*loc))
markers.printToXML(os.path.join(out, 'placement_markerset.xml'))
write_mot(os.path.join(out, 'placement_pose.mot'), 'static pose', [coordinates.get(i).getName() for i in range(coordinates.getSize())], [t0], [q])
placed_model = os.path.join(out, 'placed_model.osim.tmp')
model.printToXML(placed_model)

# IK and ID on the placed model, the pipeline's setups, the assembler converged.
os.chdir(os.path.join(pipeline, 'IK'))
ik = osim.InverseKinematicsTool('ik_setup_walk.xml')
ik.set_model_file(placed_model)
ik.set_accuracy(ACCURACY)
ik.setResultsDir(out)
ik.set_output_motion_file(os.path.join(out, 'ik_walk.mot'))
ik.run()
os.chdir(os.path.join(pipeline, 'ID'))
idt = osim.InverseDynamicsTool('id_setup_walk.xml')
idt.setModelFileName(placed_model)
idt.setCoordinatesFileName(os.path.join(out, 'ik_walk.mot'))
idt.setLowpassCutoffFrequency(6)
idt.setResultsDir(out)
idt.setOutputGenForceFileName('id_walk.sto')
idt.run()
os.remove(placed_model)
for extra in ('_ik_marker_errors.sto', '_ik_model_marker_locations.sto'):
    for f in os.listdir(out):
        if f.endswith(extra):
            os.remove(os.path.join(out, f))

print('make_rajagopal_converged: wrote', out)

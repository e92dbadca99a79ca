# The mesh benchmark's peer, run by `blobtex bench mesh --blender` inside Blender:
#   blender -b --factory-startup --python scripts/blender_peer.py -- metaballs POINTS RADIUS CELL OUT
#     Blender's own metaball polygonizer on the same blobs: one ball per line `x y z` of POINTS,
#     its kernel s(1 - r²/R²)³ at stiffness 2 and threshold 0.84375, which puts a lone ball's
#     surface at R/2 as blobtex's soft kernel does; polygonized at CELL (its `resolution`).
#   blender -b --factory-startup --python scripts/blender_peer.py -- import FILE.glb OUT
#     Blender's glTF importer on a file blobtex wrote: what came through.
#   blender -b --factory-startup --python scripts/blender_peer.py -- look FILE.glb OUT.png
#     The imported file rendered by Workbench with its texture (docs/images/mesh-in-blender.png).
# The first two write a JSON object to OUT.
import json
import sys
import time

import bpy
import numpy

# Debian 12 pairs Blender 3.4 with NumPy 1.24, which removed numpy.bool; Blender's glTF importer
# still uses it.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

args = sys.argv[sys.argv.index("--") + 1:]
mode, out = args[0], args[-1]
bpy.ops.wm.read_factory_settings(use_empty=True)
result = {"blender": bpy.app.version_string}

if mode == "metaballs":
    points, radius, cell = args[1], float(args[2]), float(args[3])
    with open(points) as f:
        centres = [tuple(map(float, line.split()[:3])) for line in f if line.strip()]
    ball = bpy.data.metaballs.new("blobs")
    ball.resolution = ball.render_resolution = cell
    ball.threshold = 0.84375
    for c in centres:
        e = ball.elements.new()
        e.co = c
        e.radius = radius
        e.stiffness = 2.0
    obj = bpy.data.objects.new("blobs", ball)
    bpy.context.scene.collection.objects.link(obj)
    start = time.perf_counter()
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    mesh = evaluated.to_mesh()
    result["seconds_polygonize"] = time.perf_counter() - start
    result["vertices"] = len(mesh.vertices)
    result["faces"] = len(mesh.polygons)
    result["triangles"] = sum(len(p.vertices) - 2 for p in mesh.polygons)
    result["balls"] = len(centres)
elif mode == "import":
    start = time.perf_counter()
    bpy.ops.import_scene.gltf(filepath=args[1])
    result["seconds_import"] = time.perf_counter() - start
    meshes = [o.data for o in bpy.context.scene.objects if o.type == "MESH"]
    mesh = meshes[0]
    result["vertices"] = len(mesh.vertices)
    result["faces"] = len(mesh.polygons)
    result["color_attributes"] = [a.name for a in mesh.color_attributes]
    result["uv_layers"] = [u.name for u in mesh.uv_layers]
    result["images"] = [[i.name, i.size[0], i.size[1]] for i in bpy.data.images]
    # The image reaches the material's base colour through an image-texture node.
    material = mesh.materials[0] if mesh.materials else None
    result["image_in_material"] = bool(material and material.use_nodes and any(
        n.type == "TEX_IMAGE" and n.image for n in material.node_tree.nodes))
elif mode == "look":
    import mathutils

    bpy.ops.import_scene.gltf(filepath=args[1])
    obj = [o for o in bpy.context.scene.objects if o.type == "MESH"][0]
    corners = [obj.matrix_world @ mathutils.Vector(c) for c in obj.bound_box]
    centre = sum(corners, mathutils.Vector()) / 8
    size = max((c - centre).length for c in corners)
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    bpy.context.scene.collection.objects.link(camera)
    camera.location = centre + mathutils.Vector((0.5, -1.0, 0.45)).normalized() * size * 3.0
    camera.rotation_euler = (centre - camera.location).to_track_quat("-Z", "Y").to_euler()
    scene = bpy.context.scene
    scene.camera = camera
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.light = "STUDIO"
    scene.display.shading.color_type = "TEXTURE"
    scene.render.resolution_x, scene.render.resolution_y = 480, 480
    scene.render.filepath = out
    bpy.ops.render.render(write_still=True)
    raise SystemExit(0)
else:
    raise SystemExit("blender_peer.py: unknown mode " + mode)

with open(out, "w") as f:
    json.dump(result, f)

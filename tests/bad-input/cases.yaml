# The bad-input corpus: one case per class of defect found (issue 22) and per format orangesim
# reads. Each case is a command line with {in} for this folder and {out} for a folder that must
# not exist afterwards; the test (tests/cli/bad_input_test.cc) runs it and asserts exit code 2,
# one error line holding every text in `says` (the file, and the key or the line), and that
# nothing was written: not {out}, and nothing in this folder. A defect found later becomes a
# file here and a case below.

# Scenario files (hold): values that would run without end, keys that are wrong, files that are
# not YAML.
- args: hold {in}/hold/lift_speed_tiny.yaml --variants {out}
  says: ["lift_speed_tiny.yaml:9", "'motion.lift_speed': 1e-09 is outside [0.001, 1]"]
- args: hold {in}/hold/substeps_huge.yaml --variants {out}
  says: ["substeps_huge.yaml:9", "'physics.substeps': 100000000 is outside [1, 100]"]
- args: hold {in}/hold/effector_claw.yaml --variants {out}
  says: ["effector_claw.yaml:4", "'effector': unknown end effector 'claw'"]
- args: hold {in}/hold/approach_zero.yaml --variants {out}
  says: ["approach_zero.yaml:7", "'grasp.approach': is zero"]
- args: hold {in}/hold/repeated_key.yaml --variants {out}
  says: ["repeated_key.yaml:10", "'object_friction' is there twice"]
- args: hold {in}/hold/object_friction_negative.yaml --variants {out}
  says: ["object_friction_negative.yaml:9", "'object_friction': -7 is outside [0, 10]"]
- args: hold {in}/hold/not_yaml.yaml --variants {out}
  says: ["not_yaml.yaml:10", "not valid YAML"]
- args: hold {in}/hold/unknown_key.yaml --variants {out}
  says: ["unknown_key.yaml:9", "unknown key 'objet_friction' (did you mean 'object_friction'?"]
- args: hold {in}/hold/nan_value.yaml --variants {out}
  says: ["nan_value.yaml:9", "'object_yaw': expected a finite number"]

# URDF, through a hold scenario's object.
- args: hold {in}/hold/urdf_malformed.yaml --variants {out}
  says: ["malformed.urdf:4", "not valid XML"]
- args: hold {in}/hold/urdf_missing_mesh.yaml --variants {out}
  says: ["missing_mesh.urdf", "mesh 'no_such_mesh.obj' not found"]
- args: hold {in}/hold/urdf_no_mass.yaml --variants {out}
  says: ["no_mass.urdf", "link 'base'", "no positive mass"]

# Experiment files (run): mistakes that ran, or mixed, or lied.
- args: run {in}/experiment/arms_twice.yaml --out {out}
  says: ["arms_twice.yaml:3", "'arms': the left arm is there twice"]
- args: run {in}/experiment/arms_empty.yaml --out {out}
  says: ["arms_empty.yaml:3", "'arms': needs at least one arm"]
- args: run {in}/experiment/seed_negative.yaml --out {out}
  says: ["seed_negative.yaml:3", "'seed': must be a whole number from 0 to"]
- args: run {in}/experiment/trials_huge.yaml --out {out}
  says: ["trials_huge.yaml:3", "'trials': 100000000 is outside [1, 100000]"]
- args: run {in}/experiment/planner_unknown.yaml --out {out}
  says: ["planner_unknown.yaml:3", "'planning.planner': unknown planner 'rrtstar'"]
- args: run {in}/experiment/model_missing.yaml --out {out}
  says: ["model_missing.yaml:3", "'model': no model folder at /nonexistent"]
- args: run {in}/experiment/approach_speed_tiny.yaml --out {out}
  says: ["approach_speed_tiny.yaml:3", "'approach.speed': 1e-09 is outside [0.001, 1]"]
- args: run {in}/experiment/objects_twice.yaml --out {out}
  says: ["objects_twice.yaml:2", "'016_pear' is there twice"]
- args: run {in}/experiment/object_unknown.yaml --out {out}
  says: ["object_unknown.yaml:2", "'objects': no URDF at"]
- args: run {in}/experiment/hold_time_huge.yaml --out {out}
  says: ["hold_time_huge.yaml:3", "'judge.hold_time': 1000000 is outside [0.01, 120]"]
- args: run {in}/../../experiments/ci/one_object.yaml --out {out} --set motion.lift_speed=0
  says: ["--set 'motion.lift_speed': 0 is outside [0.001, 1]"]

# Robot views (render) and sweeps.
- args: render {in}/render/joint_unknown.yaml --out {out}
  says: ["joint_unknown.yaml:7", "'joints.no_such_joint'", "has no moving joint"]
- args: render {in}/render/joint_out_of_limits.yaml --out {out}
  says: ["joint_out_of_limits.yaml:7", "'joints.torso_lift_joint': 9 is outside the joint's limits"]
- args: sweep {in}/sweep/axis_unknown_key.yaml --out {out}
  says: ["axis_unknown_key.yaml", "unknown key 'object_fiction'"]
- args: sweep {in}/sweep/axis_value_out_of_range.yaml --out {out}
  says: ["axis_value_out_of_range.yaml", "'object_friction': -7 is outside [0, 10]"]
- args: sweep {in}/sweep/axis_no_values.yaml --out {out}
  says: ["axis_no_values.yaml:7", "'axes[0].values': needs at least one value"]

# Jacquard and Cornell annotations: one validation for both formats.
- args: maps --dataset {in}/jacquard/inf_field --out {out} --no-progress
  says: ["inf_field/obj/0_obj_grasps.txt:1", "'inf' is not a finite number"]
- args: maps --dataset {in}/jacquard/four_fields --out {out} --no-progress
  says: ["four_fields/obj/0_obj_grasps.txt:1", "expected 5 fields"]
- args: maps --dataset {in}/jacquard/collapsed --out {out} --no-progress
  says: ["collapsed/obj/0_obj_grasps.txt:1", "the rectangle is collapsed"]
- args: maps --dataset {in}/jacquard/not_a_number --out {out} --no-progress
  says: ["not_a_number/obj/0_obj_grasps.txt:1", "'2x' is not a finite number"]
- args: maps --dataset {in}/jacquard/empty_grasps --out {out} --no-progress
  says: ["empty_grasps: no image with an annotated grasp"]
- args: maps --dataset {in}/cornell/inf_corner --out {out} --no-progress
  says: ["inf_corner/pcd0100cpos.txt:5", "the rectangle is not finite"]
- args: maps --dataset {in}/cornell/collapsed --out {out} --no-progress
  says: ["collapsed/pcd0100cpos.txt:1", "the rectangle is collapsed"]
- args: maps --dataset {in}/cornell/three_corners --out {out} --no-progress
  says: ["three_corners/pcd0100cpos.txt:1", "only 3 of 4 corners"]
- args: maps --dataset {in}/cornell/bad_corner --out {out} --no-progress
  says: ["bad_corner/pcd0100cpos.txt:2", "expected a corner 'x y'"]

# Depth images: sizes that disagree, nothing to see, not an image, the wrong kind.
- args: eval --dataset {in}/jacquard/stereo_size --depth stereo --split all --write-predictions {out}
  says: ["0_obj_stereo_depth.tiff: is 32x32, but its perfect depth", "is 64x64"]
- args: eval --dataset {in}/jacquard/empty_grasps --split all --write-predictions {out}
  says: ["empty_grasps: no annotated image"]
- args: predict --depth {in}/depth/zeros.tiff --out {out}
  says: ["zeros.tiff: depth image: no pixel in the crop has a depth"]
- args: predict --depth {in}/depth/nan.tiff --out {out}
  says: ["nan.tiff: depth image: no pixel in the crop has a depth"]
- args: predict --depth {in}/depth/not_an_image.tiff --out {out}
  says: ["not_an_image.tiff: cannot read depth image"]
- args: predict --depth {in}/depth/rgb.png --out {out}
  says: ["rgb.png: depth image has 3 channels"]

# Prediction files.
- args: eval --dataset {in}/jacquard/good --predictions {in}/predictions/bad_line.txt
  says: ["bad_line.txt:1", "'zz' is not a finite number"]
- args: eval --dataset {in}/jacquard/good --predictions {in}/predictions/no_name.txt
  says: ["no_name.txt:1", "expected 'image_name x;y;theta;opening;jaw'"]
- args: eval --dataset {in}/jacquard/good --predictions {in}/predictions/unknown_image.txt
  says: ["good: none of its 1 images has a prediction in", "unknown_image.txt"]

# Model folders: a card field out of range, weights that are not the card's, no card.
- args: predict --depth {in}/jacquard/good/obj/0_obj_perfect_depth.tiff --model {in}/model/negative_width_scale --out {out}
  says: ["negative_width_scale/card.json", "width_scale must be in (0, 10000]"]
- args: predict --depth {in}/jacquard/good/obj/0_obj_perfect_depth.tiff --model {in}/model/bad_checksum --out {out}
  says: ["bad_checksum/model.pt: its checksum", "is not the card's 0123456789abcdef"]
- args: predict --depth {in}/jacquard/good/obj/0_obj_perfect_depth.tiff --model {in}/model/no_card --out {out}
  says: ["no_card/card.json: no model card"]

# Output folders that cannot be made.
- args: predict --depth {in}/jacquard/good/obj/0_obj_perfect_depth.tiff --out {in}/README.md/sub
  says: ["README.md/sub: cannot create the folder: Not a directory"]

# Output folders that hold something already: refused before any work unless --overwrite.
- args: predict --depth {in}/jacquard/good/obj/0_obj_perfect_depth.tiff --out {in}/depth
  says: ["bad-input/depth: holds", "pass --overwrite"]
- args: maps --dataset {in}/jacquard/good --out {in}/depth --no-progress
  says: ["bad-input/depth: holds", "pass --overwrite"]
- args: dataset draw --dataset {in}/jacquard/good --out {in}/depth
  says: ["bad-input/depth: holds", "pass --overwrite"]
- args: sgt --dataset {in}/jacquard/good --oracle --split all --no-progress --out {in}/depth
  says: ["bad-input/depth: holds", "pass --overwrite"]

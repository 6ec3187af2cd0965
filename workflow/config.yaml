# Settings of workflow/Snakefile (docs/batch.md). Relative paths are relative to the folder
# snakemake runs in (the repository root with scripts/batch.sh). Override any of them with
# `--config key=value`.

# Folder of silhouette images (PNG, PGM), white shape on black. A file's stem is CLASS_INSTANCE:
# the class is everything before the last underscore (Kimia-99: trainimage4_7 is class trainimage4).
# Required for the shape pairs (target all); "" gives no pairs.
silhouettes: ""
# Where everything is written: pairs/<SOURCE>__<TARGET>/ per pair, summary.csv, summary.md,
# quality.png.
out: out/batch
# The folder of the tools; "" finds them: $MORPHKIT_BIN, else build/bin of the source checkout
# holding the Snakefile ($MORPHKIT_BUILD_DIR/bin), else P/bin of the prefix the workflow is
# installed in (P/share/morphkit/workflow), else the folder of ct-triangulate on PATH.
bin: ""

# Which pairs: "within" (every ordered pair of two different shapes of one class), "across" (every
# shape of classes[0] to every shape of classes[1]) or "list" (the pairs below, stems).
pairing: within
# within: the classes to take ([] = every class); across: exactly two classes.
classes: []
# list: [[SOURCE_STEM, TARGET_STEM], ...]
pairs: []

# Per-pair settings of the tools.
vertices: 64        # ct-triangulate --vertices
min_angle: 20       # ct-refine --min-angle
frames: 24          # arap-interp --frames
render: true        # morph-render a contact sheet per pair
sheet_frames: 6     # frames on each contact sheet
size: 256x256       # morph-render --size

# Posture target (rule posture_all): a folder with one subfolder per subject, each holding takes
# as kinect_<TAKE>.csv + mocap_<TAKE>.csv; the last take (by name) is held out for evaluation.
subjects: ""

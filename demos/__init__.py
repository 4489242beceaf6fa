"""glcompat's demos: one per chapter section whose GL side exists and one per exercise that an
experiment answers (``DEMOS``), and the chapter's own snippets in ``chapter9``.

This folder is installed as ``glcompat.demos`` (pyproject's package-dir), which is where the gallery
finds it and how the demos import each other, so that each runs as a script from anywhere
(``python demos/fog_9_9.py --out fog.png``) and as a module from the repository's root
(``python -m demos.fog_9_9``)."""
DEMOS = ["texture_9_5", "environment_9_6", "bump_9_7", "bump_functions_9_7", "bump_dot3_9_7", "blending_9_8",
         "fog_9_9", "volume_9_10", "steam_9_11", "smoke_9_12", "vapor_9_13", "billboards_volume",
         # the exercises
         "twopart_9_1", "environment_raytrace_9_4", "wagon_wheel_9_5", "striped_shirt_9_6", "filtering_9_7",
         "slices_9_9", "views_9_10", "boxes_9_11", "gas_solid_space_9_12"]

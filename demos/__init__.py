"""glcompat's demos: one per chapter section whose GL side exists (``DEMOS``), and the chapter's own
snippets in ``chapter9``.

This folder is installed as ``glcompat.demos`` (pyproject's package-dir), which is where the gallery
finds it and how the demos import each other, so that each runs as a script from anywhere
(``python demos/fog_9_9.py --out fog.png``) and as a module from the repository's root
(``python -m demos.fog_9_9``)."""
DEMOS = ["texture_9_5", "environment_9_6", "blending_9_8", "fog_9_9", "smoke_9_12", "vapor_9_13", "volume_9_10",
         "steam_9_11", "slices_9_9", "gas_solid_space_9_12", "billboards_volume"]

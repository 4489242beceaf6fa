"""glcompat's demos: one per chapter section whose GL side exists (``DEMOS``), and the chapter's own
snippets in ``chapter9``."""
DEMOS = ["texture_9_5", "environment_9_6", "blending_9_8", "fog_9_9", "smoke_9_12", "vapor_9_13"]

"""The chapter's OpenGL snippets (sections 9.5, 9.6, 9.8, 9.9), ported line for line: C syntax
turned into Python and nothing else, errata included.  They run in glcompat's book mode, which takes
each printed form as the author meant it (see glcompat.errata); every module has
``render(size) -> image`` and runs as a script (``--out file.png``)."""

"""The chapter's own algorithms, above the GL layer (which never imports this package): solid spaces
(solid), the mapping compositions (mapping), two-part mapping (twopart), bump mapping (bump,
bump_render, bump_dot3, strawberry), environment maps against ray tracing (envmap), GL's lighting
equation in float64 (lighting), and, as they land, noise and gases, volume rendering and
billboards.  Each technique has a float64 numpy reference that states the chapter's math, and a GPU
path through the public GL namespace (or a custom render pass) on the same context; the tests hold
the two against each other and against closed forms.
"""

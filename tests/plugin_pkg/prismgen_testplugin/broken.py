"""A deliberately broken plugin entry point: importing it fails."""

raise RuntimeError("this test plugin is broken on purpose")

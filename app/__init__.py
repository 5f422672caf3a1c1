"""mechmanip.app: the application layer (command line, scene files, the book tour).

The only layer that may import every other: the model (``mechmanip``), the
engines (``mechmanip.symbolic``, ``mechmanip.convex``, ``mechmanip.lcp``) and
planning (``mechmanip.planning``). Nothing below imports it.

``mechmanip.app.cli``
    The ``mechmanip`` command: ``closure``, ``equilibrium``, ``simulate``,
    ``derive`` and ``tour`` (argument parsing, exit codes, the entry point).
    The commands are in ``statics_commands`` (closure, equilibrium),
    ``simulate_command`` and ``trajectory_plot``, and ``derive_command``;
    what they share in ``cli_common``.
``mechmanip.app.scene``
    Strictly validated TOML/JSON scene files (the documented format); the
    values in ``scene_model`` (bodies are :class:`mechmanip.RigidBody`), the
    reader and its limits in ``scene_reader``.
``mechmanip.app.tour`` and ``mechmanip.app.tour_*``
    The book's worked examples, each computed and compared with the book.

Examples
--------
>>> from mechmanip.app.scene import parse_scene
>>> len(parse_scene('[[contacts]]\\npoint = [0, 0]\\nnormal = [0, 1]\\n').contacts)
1
"""

"""Sphinx configuration of the figures book (``make book``); copied into build/book-src/ by docs/build.py."""

project = "repro: the figures"
author = "repro"
extensions = ["myst_nb"]
# Show the notebooks as `make figures` executed them; never run them here.
nb_execution_mode = "off"
nb_merge_streams = True
myst_enable_extensions = ["colon_fence"]
html_theme = "alabaster"
html_static_path = ["_static"]
# A marker for tools/book_check.py: what the browser found once the page had loaded.
html_js_files = ["book_check.js"]
html_css_files = ["book.css"]
html_theme_options = {"page_width": "1200px", "sidebar_width": "260px"}
exclude_patterns = ["_build", "**.ipynb_checkpoints"]
suppress_warnings = ["mystnb.unknown_mime_type", "myst.header"]

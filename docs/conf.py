"""Sphinx configuration of the figures book (``make book``); copied into build/book-src/ by docs/build.py."""

project = "repro"
author = "repro"
html_title = "repro: the figures"
extensions = ["myst_nb", "sphinx.ext.autodoc", "sphinx.ext.autosummary", "numpydoc"]
# Show the notebooks as `make figures` executed them; never run them here.
nb_execution_mode = "off"
nb_merge_streams = True
myst_enable_extensions = ["colon_fence"]
myst_heading_anchors = 3

# The API reference (api.md): one page per module from its docstrings, members in __all__.
autosummary_generate = ["api.md"]
autodoc_default_options = {
    "members": True,
    "show-inheritance": True,
    # scikit-learn adds these to every estimator (metadata routing); they are not ours
    "exclude-members": "set_fit_request,set_predict_request,set_score_request,set_output",
}
autodoc_member_order = "bysource"
templates_path = ["_templates"]
numpydoc_show_class_members = False  # autodoc lists the members; numpydoc would list them again
numpydoc_class_members_toctree = False
numpydoc_validation_checks = set()

html_theme = "pydata_sphinx_theme"
html_theme_options = {
    "navbar_align": "left",
    "show_toc_level": 2,
    "navigation_with_keys": False,
    "header_links_before_dropdown": 6,
    "secondary_sidebar_items": ["page-toc"],
    "footer_start": ["copyright"],
    "footer_end": [],
}
# pages outside a paper have no section to navigate: the whole width for their text and tables
html_sidebars = {page: [] for page in ("index", "claims", "status", "building", "command_line", "developing")}
html_static_path = ["_static"]
# A marker for tools/book_check.py: what the browser found once the page had loaded.
html_js_files = ["book_check.js"]
html_css_files = ["book.css"]
exclude_patterns = ["_build", "**.ipynb_checkpoints", "_templates"]
suppress_warnings = ["mystnb.unknown_mime_type", "myst.header", "myst.xref_missing"]

"""Jupyter server configuration used by ``make lab``: notebooks are saved without their outputs.

Running a notebook in JupyterLab shows every output live; saving (or autosaving) writes the
notebook as it is committed: no outputs, no execution counts, only the ``tags`` cell metadata and
the ``kernelspec``/``jupytext`` notebook metadata, so exploring leaves ``git status`` clean.  The
figures a notebook saves go to ``build/figures`` (git-ignored) unless ``output_dir`` says otherwise.
"""

KEEP_NOTEBOOK_METADATA = ("kernelspec", "jupytext")


def strip_outputs(model, path=None, contents_manager=None, **kwargs):
    """pre_save_hook: clear outputs and volatile metadata of a notebook model before it is written."""
    if model.get("type") != "notebook" or not isinstance(model.get("content"), dict):
        return
    notebook = model["content"]
    for cell in notebook.get("cells", []):
        if cell.get("cell_type") == "code":
            cell["outputs"] = []
            cell["execution_count"] = None
        tags = cell.get("metadata", {}).get("tags")
        cell["metadata"] = {"tags": tags} if tags else {}
    metadata = notebook.get("metadata", {})
    notebook["metadata"] = {k: metadata[k] for k in KEEP_NOTEBOOK_METADATA if k in metadata}


c = get_config()  # noqa: F821 (provided by Jupyter when it loads this file)
c.ContentsManager.pre_save_hook = strip_outputs

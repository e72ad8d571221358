// After load, record on <body> what tools/book_check.py asserts: every image decoded, no error output.
window.addEventListener("load", function () {
  var broken = [];
  document.querySelectorAll("img").forEach(function (img) {
    if (!img.complete || img.naturalWidth === 0) broken.push(img.getAttribute("src"));
  });
  var errors = document.querySelectorAll(".output.traceback, .output.error, .cell_output .traceback").length;
  document.body.setAttribute("data-book-check", broken.length === 0 && errors === 0 ? "ok" : "fail");
  document.body.setAttribute("data-broken-images", broken.join(" "));
  document.body.setAttribute("data-error-outputs", String(errors));
});

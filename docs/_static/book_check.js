// After load, record on <body> what tools/book_check.py asserts (it reads Chromium's DOM dump):
// every image decoded, no error output, no table cut off without a scroll bar, the gallery's
// thumbnails, where the first figure sits, the page that comes next, the API entries documented.
window.addEventListener("load", function () {
  var body = document.body;
  var broken = [];
  document.querySelectorAll("img").forEach(function (img) {
    if (!img.complete || img.naturalWidth === 0) broken.push(img.getAttribute("src"));
  });
  var errors = document.querySelectorAll(".output.traceback, .output.error, .cell_output .traceback").length;
  var article = document.querySelector("article") || body;
  var right = article.getBoundingClientRect().right;
  var clipped = 0;
  document.querySelectorAll("article table").forEach(function (table) {
    var scrolls = false;
    for (var e = table; e && e !== article; e = e.parentElement) {
      var overflow = getComputedStyle(e).overflowX;
      if (overflow === "auto" || overflow === "scroll") { scrolls = true; break; }
    }
    if (!scrolls && table.getBoundingClientRect().right > right + 1) clipped += 1;
  });
  var first = article.querySelector("img");
  var next = document.querySelector("a.right-next");
  body.setAttribute("data-book-check", broken.length === 0 && errors === 0 && clipped === 0 ? "ok" : "fail");
  body.setAttribute("data-broken-images", broken.join(" "));
  body.setAttribute("data-error-outputs", String(errors));
  body.setAttribute("data-clipped-tables", String(clipped));
  body.setAttribute("data-gallery", String(document.querySelectorAll(".gallery-item img").length));
  body.setAttribute("data-first-image-top",
    first ? String(Math.round(first.getBoundingClientRect().top + window.scrollY)) : "");
  body.setAttribute("data-next", next ? next.getAttribute("href") : "");
  body.setAttribute("data-api-entries", String(document.querySelectorAll("dl.py").length));
});

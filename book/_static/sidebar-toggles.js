// sphinx-book-theme 1.3 with pydata-sphinx-theme 0.17 renders two .primary-toggle and two .secondary-toggle
// buttons on every page: one in the theme's header bar (hidden here) and one in the article header. Both
// themes wire only the first of each (document.querySelector), so the visible buttons did nothing at any
// width (pydata-sphinx-theme issue #2451). Forward their clicks to the wired button: on a phone it opens
// the sidebar as a dialog, on a wide screen sphinx-book-theme collapses the primary sidebar.
document.addEventListener("DOMContentLoaded", () => {
  for (const selector of [".primary-toggle", ".secondary-toggle"]) {
    const [wired, ...others] = document.querySelectorAll(selector);
    if (!wired) continue;
    for (const button of others) {
      button.addEventListener("click", (event) => {
        event.preventDefault();
        event.stopPropagation();
        wired.click();
      });
    }
  }
});

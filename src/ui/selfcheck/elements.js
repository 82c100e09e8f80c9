/**
 * A tiny element builder for the self-check and recorder panels: text always goes in as
 * text nodes (never innerHTML), attributes by setAttribute.
 */

/**
 * Returns a new element `tag` with `attributes` (`className` → class, `text` → a text
 * child; false/null values are skipped) and `children` (elements or strings).
 */
export function el(tag, attributes = {}, children = []) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (value === false || value === null || value === undefined) continue;
    if (name === 'text') node.textContent = String(value);
    else if (name === 'className') node.className = value;
    else node.setAttribute(name, value === true ? '' : String(value));
  }
  for (const child of children) {
    if (child === null || child === undefined || child === false) continue;
    node.append(typeof child === 'string' ? document.createTextNode(child) : child);
  }
  return node;
}

/** Returns the element with `id`, creating a `<section id>` at the end of `<body>` if missing. */
export function sectionById(id, label) {
  let section = document.getElementById(id);
  if (!section) {
    section = el('section', { id, 'aria-label': label });
    document.body.append(section);
  }
  return section;
}

// A tiny element builder for the controls: properties and attributes, text children only
// through textContent (never innerHTML).

/**
 * Creates `<tag>` with `props` (`class`, `text`, `on: { event: fn }`, attributes, or DOM
 * properties such as `checked`) and appends `children` (nodes or strings).
 */
export function el(tag, props = {}, children = []) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(props)) {
    if (value === undefined || value === null || value === false) continue;
    if (key === 'class') node.className = value;
    else if (key === 'text') node.textContent = value;
    else if (key === 'on')
      for (const [event, fn] of Object.entries(value)) node.addEventListener(event, fn);
    else if (key in node && typeof value !== 'string') node[key] = value;
    else node.setAttribute(key, value === true ? '' : String(value));
  }
  for (const child of children) node.append(child);
  return node;
}

let nextId = 0;
/** A unique id for label/input pairs. */
export function uid(prefix) {
  nextId += 1;
  return `${prefix}-${nextId}`;
}

// The page's two DOM helpers: an element by id, and an element built from a tag, attributes
// (`class`, `on...` listeners, the rest as attributes) and children.
export const $ = (id) => document.getElementById(id);

export const h = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
};

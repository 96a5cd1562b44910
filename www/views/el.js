// The element builder the views share: an element with its properties and children,
// and a link to another page of the site that opens in a new tab.

/** `<tag>` with `props` assigned and `children` (nodes or strings) appended. */
export function el(tag, props = {}, children = []) {
  const node = Object.assign(document.createElement(tag), props);
  node.append(...children);
  return node;
}

/** A link to another page of the site, in a new tab: the page keeps its state (and so
 * does a course page's frame holding it). */
export const newTabLink = (props) => el('a', { target: '_blank', rel: 'noopener', ...props });

// What the console and the results browser share: JSON requests to this server and building DOM
// elements from text. Plain ES2017; loaded before each page's own script (window.kecra).
'use strict';

window.kecra = (() => {
  // JSON from this server (a POST when `body` is given); a non-2xx answer throws an Error with
  // the server's {"error"} text and the HTTP status.
  async function api(path, body) {
    const init = { credentials: 'same-origin', headers: { Accept: 'application/json' } };
    if (body !== undefined) {
      init.method = 'POST';
      init.headers['Content-Type'] = 'application/json';
      init.body = JSON.stringify(body);
    }
    const response = await fetch(path, init);
    const text = await response.text();
    let data = null;
    try { data = text ? JSON.parse(text) : null; } catch (e) { data = null; }
    if (!response.ok) {
      const why = data && typeof data.error === 'string' ? data.error : (text || response.statusText);
      const error = new Error(`${response.status}: ${why}`);
      error.status = response.status;
      throw error;
    }
    return data;
  }

  // A DOM element: el('td', {class: 'n'}, 'text', otherNode). Strings become text nodes, never HTML.
  function el(tag, props, ...children) {
    const node = document.createElement(tag);
    for (const [key, value] of Object.entries(props || {})) {
      if (value === undefined || value === null) continue;
      if (key === 'class') node.className = value;
      else if (key === 'dataset') Object.assign(node.dataset, value);
      else if (key.startsWith('on')) node.addEventListener(key.slice(2), value);
      else node.setAttribute(key, value);
    }
    for (const child of children) {
      if (child === undefined || child === null || child === false) continue;
      node.append(child instanceof Node ? child : String(child));
    }
    return node;
  }

  return { api, el };
})();

// The heave REST API (same origin) and the display of its problem documents (RFC 9457): every
// error with a `field` (a JSON pointer into the request) is shown next to the input whose
// data-pointer names it, marked aria-invalid; the rest goes to the banner. The server's message is
// shown as it is: it quotes the limit and unit.

export class ApiProblem extends Error {
  constructor(status, problem) {
    super(problem.detail || problem.title || `HTTP ${status}`);
    this.status = status;
    this.problem = problem;
  }
}

async function request(method, path, body) {
  let res;
  try {
    res = await fetch(path, {
      method,
      headers: body === undefined ? { Accept: 'application/json' } : { 'Content-Type': 'application/json', Accept: 'application/json' },
      body: body === undefined ? undefined : JSON.stringify(body),
    });
  } catch (e) {
    throw new ApiProblem(0, { title: 'Cannot reach the heave service', detail: String(e.message || e), errors: [] });
  }
  const text = await res.text();
  let data = null;
  try {
    data = JSON.parse(text);
  } catch {
    // not JSON: reported below
  }
  if (!res.ok) {
    const problem = data && typeof data === 'object' ? data : { title: `HTTP ${res.status} ${res.statusText}`, detail: text.slice(0, 300) };
    throw new ApiProblem(res.status, { errors: [], ...problem });
  }
  if (data === null) throw new ApiProblem(res.status, { title: 'The service answered with something that is not JSON', detail: text.slice(0, 300), errors: [] });
  return { data, text };
}

export const api = {
  vehicles: () => request('GET', 'api/v1/vehicles'),
  // Every POST: api.post('/api/v1/plan', body), '/api/v1/simulate', ...
  post: (endpoint, body) => request('POST', endpoint.replace(/^\//, ''), body),
};

// Only inputs the user can see and edit take errors.
function usable(el) {
  return !el.disabled && !el.closest('[hidden]');
}

// The element for a pointer: the input with that data-pointer, else the nearest enclosing group
// (a fieldset with the data-pointer of a prefix, e.g. /vehicle for /vehicle/foo).
export function elementForPointer(root, pointer) {
  let p = pointer;
  while (p) {
    const match = [...root.querySelectorAll(`[data-pointer="${CSS.escape(p)}"]`)].find(usable);
    if (match) return match;
    p = p.slice(0, p.lastIndexOf('/'));
  }
  return null;
}

// Every input and group with a data-pointer has its error element: id + "-err".
function errorSlot(el) {
  return el.id ? document.getElementById(`${el.id}-err`) : null;
}

export function clearProblems(root) {
  for (const el of root.querySelectorAll('[aria-invalid="true"]')) el.removeAttribute('aria-invalid');
  // (Only the slots that show a message: a 100-leg table has 400 empty ones, rewritten on every plan.)
  for (const el of root.querySelectorAll('.err:not([hidden])')) {
    el.textContent = '';
    el.hidden = true;
  }
  for (const el of root.querySelectorAll('.has-error')) el.classList.remove('has-error');
}

// Shows a problem: field errors next to their inputs, the rest in the banner. `toInput` maps a
// request pointer to an input pointer (the request's shape depends on the number of legs).
// Returns the first element that got an error, to move the focus there.
export function showProblem(root, banner, problem, toInput = (p) => p) {
  const leftover = [];
  let first = null;
  for (const e of problem.errors ?? []) {
    const el = e.field ? elementForPointer(root, toInput(e.field)) : null;
    const slot = el && errorSlot(el);
    if (!slot) {
      leftover.push(e);
      continue;
    }
    // A group that holds the error for one of its unknown children names that child.
    const exact = el.dataset.pointer === toInput(e.field);
    const text = exact ? e.message : `${e.field}: ${e.message}`;
    slot.textContent = slot.hidden ? text : `${slot.textContent}; ${text}`;
    slot.hidden = false;
    slot.dataset.code = e.code ?? '';
    el.setAttribute('aria-invalid', 'true');
    el.closest('.field, td, fieldset')?.classList.add('has-error');
    // A collapsed group opens to show its error.
    for (let d = el.closest('details'); d; d = d.parentElement?.closest('details')) d.open = true;
    first ??= el;
  }
  if (leftover.length > 0 || !(problem.errors?.length > 0)) {
    showBanner(banner, problem, leftover);
  }
  return first;
}

export function showBanner(banner, problem, errors = []) {
  banner.replaceChildren();
  const title = document.createElement('strong');
  title.textContent = problem.title || 'Error';
  banner.append(title);
  if (problem.status) banner.append(` (HTTP ${problem.status})`);
  if (errors.length === 0 && problem.detail) {
    const d = document.createElement('p');
    d.textContent = problem.detail;
    banner.append(d);
  }
  if (errors.length > 0) {
    const ul = document.createElement('ul');
    for (const e of errors) {
      const li = document.createElement('li');
      if (e.field) {
        const code = document.createElement('code');
        code.textContent = e.field;
        li.append(code, ': ');
      }
      li.append(e.message);
      ul.append(li);
    }
    banner.append(ul);
  }
  banner.hidden = false;
}

export function hideBanner(banner) {
  banner.hidden = true;
  banner.replaceChildren();
}

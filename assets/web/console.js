// The operator console of `kecra serve` (docs/console.md): start a thread, review the sub-tasks
// and the executed poses, answer, rewind to a checkpoint that waited, and follow the agent live.
// Plain ES2017, no framework. Every text that comes from the server is inserted as text
// (textContent or a text node), never as HTML.
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  const WAITING = ['awaiting_tasks', 'awaiting_poses'];
  const POLL_MS = 1000;          // fallback when the event stream fails
  const THREAD_LIST_MS = 5000;   // the thread list is refreshed this often

  // What is open now.
  const view = {
    id: null,          // the open thread's id
    thread: null,      // its latest THREAD
    imageSrc: '',      // the scene image's URL shown now
    source: null,      // EventSource of the open thread
    poll: null,        // polling timer when the event stream failed
    fetching: false,   // a GET of the thread is in flight ...
    refetch: false,    // ... and another was asked for meanwhile
    posting: false,    // an answer, rewind or continue request is in flight
    rewindCp: null,    // the checkpoint shown in the rewind panel
  };

  // ---- helpers ---------------------------------------------------------------------------

  const { api, el } = window.kecra;  // common.js

  // A table: headers, then rows of cells (strings or nodes).
  function table(id, headers, rows, className) {
    return el('table', { id, class: className || 'grid' },
      el('thead', {}, el('tr', {}, ...headers.map((h) => el('th', {}, h)))),
      el('tbody', {}, ...rows.map((cells) => el('tr', {}, ...cells.map((c) => el('td', {}, c))))));
  }

  function fixed(value, digits) {
    return typeof value === 'number' && isFinite(value) ? value.toFixed(digits) : String(value);
  }

  function showError(message) {
    const box = $('error');
    box.textContent = message;
    box.hidden = false;
  }

  function clearError() {
    $('error').hidden = true;
    $('error').textContent = '';
  }

  const enc = encodeURIComponent;
  const threadUrl = (id) => `api/threads/${enc(id)}`;

  // ---- the page's start: info and the thread list ---------------------------------------

  async function loadInfo() {
    try {
      const info = await api('api/info');
      fillSelect($('scenario'), info.scenarios || [], info.scenario);
      fillSelect($('mode'), info.modes || [], info.mode);
      $('info').textContent = `kecra ${info.version || ''} · scenario ${info.scenario || ''} · ` +
        `mode ${info.mode || ''} · model ${info.model || ''}`;
      $('results-link').hidden = !info.results;
    } catch (e) {
      showError(`cannot read api/info: ${e.message}`);
    }
  }

  function fillSelect(select, values, chosen) {
    select.replaceChildren(...values.map((v) => el('option', { value: v }, v)));
    if (values.includes(chosen)) select.value = chosen;
  }

  async function loadThreads() {
    let threads;
    try {
      threads = (await api('api/threads')).threads || [];
    } catch (e) {
      showError(`cannot list the threads: ${e.message}`);
      return;
    }
    $('threads-empty').hidden = threads.length > 0;
    $('threads').replaceChildren(...threads.map((t) => el('li', {},
      el('button', {
        type: 'button',
        class: 'thread' + (t.id === view.id ? ' selected' : ''),
        dataset: { id: t.id },
        onclick: () => openThread(t.id),
      },
      el('span', { class: `status ${t.status}` }, t.status),
      ' ', el('span', { class: 'instruction' }, t.instruction),
      el('span', { class: 'muted small-text' }, `${t.id} · ${t.steps} steps · ${t.updated_at || ''}`)))));
  }

  async function startThread(event) {
    event.preventDefault();
    clearError();
    const instruction = $('instruction').value.trim();
    if (!instruction) {
      showError('type an instruction first');
      return;
    }
    $('start').disabled = true;
    $('start-note').textContent = 'starting: the agent plans the sub-tasks ...';
    try {
      const thread = await api('api/threads', { instruction, scenario: $('scenario').value, mode: $('mode').value });
      $('instruction').value = '';
      openThread(thread.id, thread);
      loadThreads();
    } catch (e) {
      showError(e.message);
    } finally {
      $('start').disabled = false;
      $('start-note').textContent = '';
    }
  }

  // ---- one thread: open, follow, render ---------------------------------------------------

  function openThread(id, thread) {
    if (view.id !== id) {
      stopFollowing();
      view.id = id;
      view.thread = null;
      view.imageSrc = '';
      view.rewindCp = null;
      $('rewind-panel').hidden = true;
      $('correction').value = '';
      $('scene-image').removeAttribute('src');
      history.replaceState(null, '', `#thread=${enc(id)}`);
      follow();
    }
    $('thread').hidden = false;
    for (const button of document.querySelectorAll('#threads button.thread')) {
      button.classList.toggle('selected', button.dataset.id === id);
    }
    if (thread) render(thread);
    fetchThread();
  }

  // Fetches the open thread and renders it; calls made meanwhile collapse into one more fetch.
  async function fetchThread() {
    if (view.fetching) {
      view.refetch = true;
      return;
    }
    view.fetching = true;
    try {
      do {
        view.refetch = false;
        const id = view.id;
        if (!id) break;
        try {
          const thread = await api(threadUrl(id));
          if (view.id === id) render(thread);
        } catch (e) {
          if (view.id === id) showError(`cannot read thread ${id}: ${e.message}`);
        }
      } while (view.refetch);
    } finally {
      view.fetching = false;
    }
  }

  // Live progress: the thread's event stream, or polling once it fails.
  function follow() {
    const id = view.id;
    if (!window.EventSource) {
      startPolling();
      return;
    }
    const source = new EventSource(`${threadUrl(id)}/events`, { withCredentials: true });
    view.source = source;
    $('live').textContent = 'live: following the event stream';
    source.addEventListener('activity', (e) => {
      const data = parse(e.data);
      if (data && view.id === id) setActivity(data.activity, true);
    });
    source.addEventListener('checkpoint', () => { if (view.id === id) fetchThread(); });
    source.addEventListener('thread', () => { if (view.id === id) fetchThread(); });
    source.onerror = () => {
      source.close();
      if (view.source === source) {
        view.source = null;
        startPolling();
      }
    };
  }

  function startPolling() {
    if (view.poll) return;
    $('live').textContent = `live: polling every ${POLL_MS / 1000} s`;
    view.poll = setInterval(fetchThread, POLL_MS);
  }

  function stopFollowing() {
    if (view.source) view.source.close();
    view.source = null;
    if (view.poll) clearInterval(view.poll);
    view.poll = null;
  }

  function parse(text) {
    try { return JSON.parse(text); } catch (e) { return null; }
  }

  function setActivity(activity, busy) {
    $('activity').textContent = activity || (busy ? 'working ...' : 'idle');
  }

  // The number of LLM calls: the state holds their count (or, from an older server, the list).
  function llmCalls(thread) {
    const calls = (thread.state || {}).llm_calls;
    if (typeof calls === 'number') return calls;
    if (Array.isArray(calls)) return calls.length;
    return thread.llm_calls !== undefined ? thread.llm_calls : '';
  }

  function render(thread) {
    const before = view.thread;
    view.thread = thread;
    const state = thread.state || {};

    $('thread-id').textContent = thread.id;
    $('thread-instruction').textContent = thread.instruction;
    const status = $('thread-status');
    status.textContent = thread.status;
    status.className = `status ${thread.status}`;
    $('steps').textContent = String(thread.steps);
    $('fixes').textContent = state.fixes !== undefined ? String(state.fixes) : '';
    $('llm-calls').textContent = String(llmCalls(thread));
    $('thread-scenario').textContent = `${thread.scenario} / ${thread.mode}`;
    $('thread-checkpoint').textContent = String(thread.checkpoint_id);
    setActivity(thread.activity, thread.busy);
    $('thread-error').textContent = thread.error || '';
    $('thread-error').hidden = !thread.error;
    $('continue').hidden = thread.status !== 'stopped';

    renderImage(thread);
    $('review-kind').textContent = thread.review ? `(${thread.review.kind}, round ${thread.review.round})` : '';
    renderReview($('review'), thread.review, '', thread.status);
    $('answer-controls').hidden = !WAITING.includes(thread.status);
    renderOutcome(thread.outcome);
    renderHistory(thread);
    renderProblems(state);
    renderRetrievals(state.retrievals || []);
    updateControls();

    if (!before || before.status !== thread.status || before.steps !== thread.steps) loadThreads();
  }

  // The scene at the latest checkpoint; a new URL only when the checkpoint or the overlay changed.
  function renderImage(thread) {
    const image = $('scene-image');
    const detections = $('detections').checked;
    const src = `${threadUrl(thread.id)}/image/${thread.checkpoint_id}${detections ? '?detections=1' : ''}`;
    if (src === view.imageSrc) return;
    view.imageSrc = src;
    image.dataset.checkpoint = String(thread.checkpoint_id);
    $('scene-caption').textContent = `checkpoint ${thread.checkpoint_id}${detections ? ', with detections' : ''} (loading)`;
    image.onload = () => {
      if (view.imageSrc === src) $('scene-caption').textContent = `checkpoint ${thread.checkpoint_id}${detections ? ', with detections' : ''}`;
    };
    image.onerror = () => {
      if (view.imageSrc === src) $('scene-caption').textContent = `no image for checkpoint ${thread.checkpoint_id}`;
    };
    image.src = src;
  }

  // A review (the current one, or a checkpoint's in the rewind panel) into `box`; `prefix` keeps ids apart.
  function renderReview(box, review, prefix, status) {
    if (!review) {
      box.replaceChildren(el('p', { class: 'muted' }, status === 'running' ? 'The agent is working.' : 'Nothing to answer now.'));
      return;
    }
    const parts = [];
    if (review.message) parts.push(el('p', { id: `${prefix}review-message`, class: 'message' }, review.message));
    if (review.kind === 'tasks') {
      parts.push(el('h3', {}, `Proposed sub-tasks (round ${review.round})`));
      parts.push(tasksTable(`${prefix}tasks-table`, review.tasks || []));
    } else {
      parts.push(el('h3', {}, `Executed poses (round ${review.round})`));
      parts.push(table(`${prefix}poses-table`, ['#', 'x', 'y', 'z', 'roll', 'pitch', 'yaw', 'arm', 'gripper'],
        (review.poses || []).map((p, i) => [String(i)].concat(p.slice(0, 6).map((v) => fixed(v, 3)),
          [`${p[6]} ${p[6] === 1 ? 'left' : 'right'}`, `${p[7]} ${p[7] === 1 ? 'closed' : 'open'}`])),
        'grid numbers'));
      parts.push(renderExecution(review.execution, prefix));
      if ((review.tasks || []).length) {
        parts.push(el('h3', {}, 'Approved sub-tasks'));
        parts.push(tasksTable(`${prefix}approved-tasks-table`, review.tasks));
      }
    }
    if (review.environment) {
      parts.push(el('h3', {}, 'Environment (what perception saw)'));
      parts.push(el('pre', { id: `${prefix}environment`, class: 'environment' }, review.environment));
    }
    box.replaceChildren(...parts);
  }

  function tasksTable(id, tasks) {
    return table(id, ['#', 'action', 'object', 'arm', 'relation', 'reference', 'description'],
      tasks.map((t, i) => [String(i + 1), t.action, t.object, t.arm, t.relation || '', t.reference || '', t.description || '']));
  }

  function renderExecution(report, prefix) {
    if (!report) return el('p', { class: 'muted' }, 'Not executed.');
    const events = (report.events || []).map((e) =>
      el('li', {}, `t=${fixed(e.t, 2)} s${e.pose >= 0 ? ` pose ${e.pose}` : ''}: ${e.text}`));
    const issues = (report.issues || []).map((i) => el('li', {}, typeof i === 'string' ? i : (i.text || JSON.stringify(i))));
    const dropped = report.dropped_objects || [];
    return el('div', { id: `${prefix}execution`, class: 'execution' },
      el('h3', {}, 'Execution'),
      el('p', {}, 'status ', el('strong', { id: `${prefix}execution-status` }, report.status),
        report.sim_seconds !== undefined ? ` after ${fixed(report.sim_seconds, 2)} s simulated` : ''),
      issues.length ? el('div', {}, 'issues', el('ul', {}, ...issues)) : null,
      el('div', {}, 'events', events.length ? el('ul', { id: `${prefix}execution-events` }, ...events) : el('span', { class: 'muted' }, ' none')),
      el('p', { id: `${prefix}dropped` }, 'dropped objects: ', dropped.length ? dropped.join(', ') : 'none'));
  }

  function renderOutcome(outcome) {
    const box = $('outcome');
    box.hidden = !outcome;
    if (!outcome) {
      box.replaceChildren();
      return;
    }
    // The goal is judged for threads the console started; null for others (kecra chat's).
    const goal = outcome.goal;
    box.replaceChildren(
      el('h2', {}, 'Outcome'),
      el('p', {}, 'episode ', el('strong', { id: 'outcome-status' }, outcome.status), ': ', outcome.detail || ''),
      el('p', {}, `${outcome.steps} steps, ${outcome.fixes} pose fixes, ${outcome.llm_calls} LLM calls`),
      goal
        ? el('p', { id: 'goal', class: goal.holds ? 'good' : 'bad' }, goal.holds ? 'goal holds' : 'goal not met',
          goal.status ? el('span', { class: 'muted' }, ` (trial status ${goal.status})`) : null)
        : el('p', { id: 'goal', class: 'muted' }, 'goal not judged (the thread was not started here)'),
      goal ? table('goal-verdicts', ['goal', 'holds', 'measured'],
        (goal.verdicts || []).map((v) => [v.what || v.predicate || '', v.holds ? 'yes' : 'no', v.reason || ''])) : null);
  }

  // Every checkpoint, with branch numbers: a checkpoint whose parent already has a child starts a new branch.
  function renderHistory(thread) {
    const rows = (thread.history || []).slice().sort((a, b) => a.checkpoint_id - b.checkpoint_id);
    const branchOf = new Map();
    const hasChild = new Set();
    let branches = 0;
    for (const row of rows) {
      const parent = row.parent_id;
      let branch;
      if (parent === null || parent === undefined || !branchOf.has(parent) || hasChild.has(parent)) branch = ++branches;
      else branch = branchOf.get(parent);
      if (parent !== null && parent !== undefined) hasChild.add(parent);
      branchOf.set(row.checkpoint_id, branch);
    }
    const busy = thread.busy || view.posting;
    $('history').tBodies[0].replaceChildren(...rows.map((row) => {
      const branch = branchOf.get(row.checkpoint_id);
      const rewind = row.status === 'interrupted'
        ? el('button', {
          type: 'button', class: 'rewind-here small', id: `rewind-${row.checkpoint_id}`,
          dataset: { checkpoint: String(row.checkpoint_id) },
          onclick: () => openRewind(row.checkpoint_id),
        }, 'rewind here')
        : '';
      if (rewind && busy) rewind.disabled = true;
      const answer = row.answer === null || row.answer === undefined ? '' : row.answer;
      const tr = el('tr', {
        class: (row.on_branch ? 'on-branch' : 'off-branch') + (row.checkpoint_id === thread.checkpoint_id ? ' current' : ''),
        dataset: { checkpoint: String(row.checkpoint_id), branch: String(branch), onBranch: String(!!row.on_branch) },
      },
      el('td', { class: `marker ${row.on_branch ? 'on' : 'off'}`, title: row.on_branch ? 'on the current branch' : 'on another branch' },
        row.on_branch ? '●' : '○'),
      el('td', {}, String(row.checkpoint_id)),
      el('td', {}, `branch ${branch}`),
      el('td', { class: `node depth-${Math.min(branch - 1, 6)}` }, row.node),
      el('td', {}, row.status),
      el('td', {}, String(row.step_count)),
      el('td', {}, row.steps === undefined ? '' : String(row.steps)),
      el('td', { class: 'answer' }, answer),
      el('td', {}, row.parent_id === null || row.parent_id === undefined ? '' : String(row.parent_id)),
      el('td', {}, rewind));
      return tr;
    }));
  }

  function renderProblems(state) {
    const errors = state.validation_errors || [];
    $('validation-errors').replaceChildren(...(errors.length ? errors.map((e) => el('li', {}, e))
      : [el('li', { class: 'muted' }, 'none')]));
    const fixes = state.pose_fix_events || [];
    $('pose-fixes').replaceChildren(...(fixes.length ? fixes.map((f) => el('li', {}, `pose round ${f.pose_round}: `,
      el('ul', {}, ...(f.problems || []).map((p) => el('li', {}, p)))))
      : [el('li', { class: 'muted' }, 'none')]));
  }

  function renderRetrievals(retrievals) {
    const box = $('retrievals');
    if (!retrievals.length) {
      box.replaceChildren(el('p', { class: 'muted' }, 'Nothing retrieved (yet, or not in this mode).'));
      return;
    }
    box.replaceChildren(...retrievals.map((r) => el('div', { class: 'retrieval' },
      el('h3', {}, `${r.point}: `, el('q', {}, r.query)),
      (r.hits || []).length
        ? table(null, ['similarity', 'text', 'key'], r.hits.map((h) => [fixed(h.similarity, 3), h.text, h.key]))
        : el('p', { class: 'muted' }, 'nothing found'))));
  }

  // Answer controls are off while the thread works or a request of ours is in flight.
  function updateControls() {
    const thread = view.thread;
    const busy = !thread || thread.busy || view.posting;
    const waiting = thread && WAITING.includes(thread.status);
    for (const id of ['approve', 'send-correction', 'correction']) $(id).disabled = busy || !waiting;
    for (const id of ['rewind-approve', 'rewind-send', 'rewind-correction']) $(id).disabled = busy;
    $('continue').disabled = busy;
    for (const button of document.querySelectorAll('#history button.rewind-here')) button.disabled = busy;
  }

  // POSTs an answer-like request for the open thread, then follows what it started.
  async function post(path, body, after) {
    clearError();
    view.posting = true;
    updateControls();
    try {
      await api(`${threadUrl(view.id)}/${path}`, body);
      if (after) after();
    } catch (e) {
      showError(e.message);
    } finally {
      view.posting = false;
      updateControls();
      fetchThread();
    }
  }

  function approve() {
    post('answer', { approve: true });
  }

  function sendCorrection() {
    const correction = $('correction').value.trim();
    if (!correction) {
      showError('type a correction first (or approve)');
      return;
    }
    post('answer', { correction }, () => { $('correction').value = ''; });
  }

  // ---- rewinding ---------------------------------------------------------------------------

  async function openRewind(cp) {
    clearError();
    const id = view.id;
    let checkpoint;
    try {
      checkpoint = await api(`${threadUrl(id)}/checkpoints/${cp}`);
    } catch (e) {
      showError(`cannot read checkpoint ${cp}: ${e.message}`);
      return;
    }
    if (view.id !== id) return;
    view.rewindCp = cp;
    $('rewind-checkpoint').textContent = `${cp} (${checkpoint.node}, step ${checkpoint.step_count})`;
    renderReview($('rewind-review'), checkpoint.review, 'rewind-', 'interrupted');
    $('rewind-correction').value = '';
    $('rewind-panel').hidden = false;
    $('rewind-panel').scrollIntoView({ block: 'nearest' });
  }

  function closeRewind() {
    view.rewindCp = null;
    $('rewind-panel').hidden = true;
  }

  function rewind(answer) {
    const cp = view.rewindCp;
    if (cp === null) return;
    post('rewind', Object.assign({ checkpoint_id: cp }, answer), closeRewind);
  }

  function rewindApprove() {
    rewind({ approve: true });
  }

  function rewindCorrection() {
    const correction = $('rewind-correction').value.trim();
    if (!correction) {
      showError('type a correction first (or approve from here)');
      return;
    }
    rewind({ correction });
  }

  // ---- wiring ------------------------------------------------------------------------------

  function init() {
    $('new-thread').addEventListener('submit', startThread);
    $('refresh-threads').addEventListener('click', loadThreads);
    $('approve').addEventListener('click', approve);
    $('send-correction').addEventListener('click', sendCorrection);
    $('continue').addEventListener('click', () => post('continue', {}));
    $('rewind-approve').addEventListener('click', rewindApprove);
    $('rewind-send').addEventListener('click', rewindCorrection);
    $('rewind-cancel').addEventListener('click', closeRewind);
    $('detections').addEventListener('change', () => { if (view.thread) renderImage(view.thread); });
    window.addEventListener('error', (e) => showError(`page error: ${e.message}`));
    loadInfo();
    loadThreads().then(() => {
      const match = /^#thread=(.+)$/.exec(location.hash);
      if (match) openThread(decodeURIComponent(match[1]));
    });
    setInterval(loadThreads, THREAD_LIST_MS);
  }

  init();
})();

// The results browser of `kecra serve --results DB` (docs/console.md): the runs, Table 1 with its
// intervals, the trials with filters, and one trial's facts, dialogue, goal, images and video.
// Plain ES2017, no framework; every text from the server is inserted as text, never as HTML.
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  const enc = encodeURIComponent;
  const PAGE = 50;  // trials per page
  // The trial statuses of harness/trial_result.hpp; values seen in the data are added.
  const STATUSES = ['success', 'goal_not_met', 'step_cap', 'invalid_output', 'llm_error', 'simulation_error', 'crash'];
  // Fields of a trial shown apart from the facts table.
  const NOT_FACTS = new Set(['dialogue', 'goal', 'verdicts', 'images', 'video', 'episode', 'retrievals', 'perception']);

  const page = { offset: 0, total: 0, selected: null };

  const { api, el } = window.kecra;  // common.js

  const row = (cells, props) => el('tr', props || {}, ...cells.map((c) => el('td', {}, c === null || c === undefined ? '' : c)));

  function number(value, digits) {
    return typeof value === 'number' && isFinite(value) ? value.toFixed(digits) : '—';
  }

  function showError(message) {
    $('error').textContent = message;
    $('error').hidden = false;
  }

  // ---- runs and Table 1 ------------------------------------------------------------------

  async function loadRuns() {
    const runs = (await api('api/results/runs')).runs || [];
    $('runs-table').tBodies[0].replaceChildren(...runs.map((r) => row([r.run_id, r.suite, r.hash, r.shard, r.host,
      r.revision, r.build, r.started_at, r.ended_at, r.status])));
  }

  async function loadTable1() {
    const data = await api('api/results/table1');
    const rows = data.rows || [];
    // Rates are fractions; show them as percent (a server that sends percent already is shown as is).
    const scale = rows.every((r) => typeof r.rate_high !== 'number' || r.rate_high <= 1) ? 100 : 1;
    $('table1').tBodies[0].replaceChildren(...rows.map((r) => row([r.set, r.variant, r.mode, r.category, r.trials,
      r.successes,
      `${number(r.rate * scale, 1)} % [${number(r.rate_low * scale, 1)}, ${number(r.rate_high * scale, 1)}]`,
      `${number(r.steps_mean, 2)} [${number(r.steps_low, 2)}, ${number(r.steps_high, 2)}]`])));
    $('table1-markdown').textContent = data.markdown || '';
    return rows;
  }

  // ---- trials ------------------------------------------------------------------------------

  function fillFilter(select, values) {
    const chosen = select.value;
    const unique = [...new Set(values.filter((v) => v !== undefined && v !== null && v !== ''))].sort();
    select.replaceChildren(el('option', { value: '' }, 'any'), ...unique.map((v) => el('option', { value: v }, v)));
    if (unique.includes(chosen)) select.value = chosen;
  }

  async function loadTrials() {
    const query = new URLSearchParams({
      status: $('filter-status').value,
      category: $('filter-category').value,
      mode: $('filter-mode').value,
      offset: String(page.offset),
      limit: String(PAGE),
    });
    let data;
    try {
      data = await api(`api/results/trials?${query}`);
    } catch (e) {
      showError(`cannot list the trials: ${e.message}`);
      return;
    }
    const trials = data.trials || [];
    page.total = data.total || 0;
    $('trials-total').textContent = `(${page.total})`;
    $('trials-table').tBodies[0].replaceChildren(...trials.map((t) => {
      const tr = row([t.label, t.category, t.mode, t.family, t.status, t.steps, t.fixes, number(t.wall_seconds, 1)], {
        class: page.selected === `${t.stream}/${t.index}` ? 'selected' : null,
        'data-stream': t.stream,
        'data-index': String(t.index),
        tabindex: '0',
        onclick: () => openTrial(t.stream, t.index),
        onkeydown: (e) => { if (e.key === 'Enter') openTrial(t.stream, t.index); },
      });
      return tr;
    }));
    const last = Math.min(page.offset + trials.length, page.total);
    $('page-note').textContent = page.total ? `${page.offset + 1}–${last} of ${page.total}` : 'no trials match';
    $('prev').disabled = page.offset === 0;
    $('next').disabled = page.offset + PAGE >= page.total;
  }

  function filtersChanged() {
    page.offset = 0;
    loadTrials();
  }

  // Scalar fields as rows; nested objects (timings, ...) as "timings.total_s".
  function factRows(object, prefix) {
    const rows = [];
    for (const [key, value] of Object.entries(object)) {
      if (!prefix && NOT_FACTS.has(key)) continue;
      const name = prefix ? `${prefix}.${key}` : key;
      if (value !== null && typeof value === 'object' && !Array.isArray(value)) rows.push(...factRows(value, name));
      else if (Array.isArray(value)) rows.push([name, value.map((v) => (typeof v === 'object' ? JSON.stringify(v) : String(v))).join(', ')]);
      else rows.push([name, typeof value === 'number' && !Number.isInteger(value) ? value.toFixed(3) : String(value)]);
    }
    return rows;
  }

  async function openTrial(stream, index) {
    const base = `api/results/trials/${enc(stream)}/${enc(String(index))}`;
    let trial;
    try {
      trial = await api(base);
    } catch (e) {
      showError(`cannot read trial ${stream}/${index}: ${e.message}`);
      return;
    }
    page.selected = `${stream}/${index}`;
    for (const tr of $('trials-table').tBodies[0].rows) {
      tr.classList.toggle('selected', tr.dataset.stream === stream && tr.dataset.index === String(index));
    }
    $('trial').hidden = false;
    $('trial-label').textContent = trial.label || `${stream}/${index}`;
    $('trial-facts').tBodies[0].replaceChildren(...factRows(trial, '').map((cells) => row(cells)));

    // The goal: {"holds", "verdicts"}, or the trial record's plain list of verdicts.
    const goal = trial.goal && !Array.isArray(trial.goal) ? trial.goal
      : { verdicts: Array.isArray(trial.goal) ? trial.goal : (trial.verdicts || []) };
    const verdicts = goal.verdicts || [];
    const holds = goal.holds !== undefined ? goal.holds : verdicts.length > 0 && verdicts.every((v) => v.holds);
    $('trial-goal').textContent = holds ? 'goal holds' : 'goal not met';
    $('trial-goal').className = holds ? 'good' : 'bad';
    $('trial-verdicts').tBodies[0].replaceChildren(...verdicts.map((v) =>
      row([v.what || v.predicate || '', v.holds ? 'yes' : 'no', v.reason || ''])));

    $('trial-dialogue').replaceChildren(...(trial.dialogue || []).map((turn) => (typeof turn === 'string'
      ? el('li', {}, turn)
      : el('li', {}, el('span', { class: 'speaker' }, `${turn.speaker || turn.role || ''}: `), turn.text || ''))));

    const images = trial.images || [];
    $('trial-images').replaceChildren(...images.map((name, n) => el('figure', {},
      el('img', { src: `${base}/images/${n}`, alt: `checkpoint image ${n}`, class: 'checkpoint', loading: 'lazy' }),
      el('figcaption', {}, String(name)))));
    if (!images.length) $('trial-images').append(el('p', { class: 'muted' }, 'no images recorded'));

    const video = $('trial-video');
    $('trial-video-box').hidden = !trial.video;
    if (trial.video) video.src = `${base}/video`;
    else video.removeAttribute('src');
    $('trial').scrollIntoView({ block: 'start' });
  }

  // ---- start -------------------------------------------------------------------------------

  async function init() {
    $('prev').addEventListener('click', () => { page.offset = Math.max(0, page.offset - PAGE); loadTrials(); });
    $('next').addEventListener('click', () => { page.offset += PAGE; loadTrials(); });
    for (const id of ['filter-status', 'filter-category', 'filter-mode']) $(id).addEventListener('change', filtersChanged);
    window.addEventListener('error', (e) => showError(`page error: ${e.message}`));

    let info;
    try {
      info = await api('api/info');
    } catch (e) {
      showError(`cannot read api/info: ${e.message}`);
      return;
    }
    $('info').textContent = `kecra ${info.version || ''}`;
    if (!info.results) {
      $('no-results').hidden = false;
      return;
    }
    $('results-body').hidden = false;
    fillFilter($('filter-status'), STATUSES);
    try {
      await loadRuns();
      const rows = await loadTable1();
      fillFilter($('filter-category'), rows.map((r) => r.category));
      fillFilter($('filter-mode'), rows.map((r) => r.mode));
    } catch (e) {
      showError(`cannot read the results: ${e.message}`);
    }
    // Categories and modes seen in the trials too (a database without a Table 1 suite).
    try {
      const all = (await api('api/results/trials?offset=0&limit=500')).trials || [];
      fillFilter($('filter-status'), STATUSES.concat(all.map((t) => t.status)));
      fillFilter($('filter-category'), [...$('filter-category').options].map((o) => o.value).concat(all.map((t) => t.category)));
      fillFilter($('filter-mode'), [...$('filter-mode').options].map((o) => o.value).concat(all.map((t) => t.mode)));
    } catch (e) {
      // the list below reports it
    }
    loadTrials();
  }

  init();
})();

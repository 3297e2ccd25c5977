// results/<suite>/index.html: the episode table, its filters, and the viewer of a rendered
// episode (contact sheet, frame scrubber, video). report_html.cc embeds this file; the data is
// the JSON in <script id="furrow-data">. Data reaches the page as text (textContent), never as
// markup. The filters and the open episode live in the URL's hash (#outcome=failure&episode=7),
// so a view can be bookmarked or sent.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('furrow-data').textContent);
  const col = {};
  data.columns.forEach((name, i) => { col[name] = i; });
  const rows = data.rows;
  const kMaxRows = 1000;  // rows drawn at once; the count says how many match
  const filters = ['task', 'method', 'seed', 'outcome', 'reason'];
  const $ = (id) => document.getElementById(id);

  // a file the page names that does not load is said on the page (the browser test reads it)
  const loadErrors = [];
  window.addEventListener('error', (e) => {
    const t = e.target;
    const what = t && t !== window ? 'missing file ' + (t.currentSrc || t.src || t.tagName) : String(e.message);
    loadErrors.push(what);
    $('load-errors').textContent = loadErrors.length + ' problem(s) on this page: ' + loadErrors.join('; ');
  }, true);

  const value = (r, f) => {
    if (f === 'outcome') return r[col.success] ? 'success' : 'failure';
    if (f === 'reason') return r[col.reason] || '(success)';
    return String(r[col[f]]);
  };

  for (const f of filters) {
    const select = $('filter-' + f);
    const values = [];
    const seen = new Set();
    for (const r of rows) {
      const v = value(r, f);
      if (!seen.has(v)) { seen.add(v); values.push(v); }
    }
    if (f !== 'task' && f !== 'method') values.sort();
    select.add(new Option('all', ''));
    for (const v of values) select.add(new Option(v, v));
    select.addEventListener('change', () => { update(); writeHash(); });
  }
  $('filter-rendered').addEventListener('change', () => { update(); writeHash(); });

  let openEpisode = -1;

  function readHash() {
    const p = new URLSearchParams(location.hash.slice(1));
    for (const f of filters) {
      const select = $('filter-' + f);
      const v = p.get(f) || '';
      select.value = Array.from(select.options).some((o) => o.value === v) ? v : '';
    }
    $('filter-rendered').checked = p.get('rendered') === '1';
    const id = p.has('episode') ? Number(p.get('episode')) : -1;
    return Number.isInteger(id) ? id : -1;
  }

  function writeHash() {
    const p = new URLSearchParams();
    for (const f of filters) if ($('filter-' + f).value) p.set(f, $('filter-' + f).value);
    if ($('filter-rendered').checked) p.set('rendered', '1');
    if (openEpisode >= 0) p.set('episode', String(openEpisode));
    history.replaceState(null, '', '#' + p.toString());
  }

  function matching() {
    const want = filters.map((f) => $('filter-' + f).value);
    const renderedOnly = $('filter-rendered').checked;
    return rows.filter((r) => filters.every((f, i) => !want[i] || value(r, f) === want[i]) &&
                              (!renderedOnly || r[col.render] >= 0));
  }

  function cell(tr, text, className) {
    const td = tr.insertCell();
    td.textContent = text;
    if (className) td.className = className;
  }

  const number = (x, digits) => (typeof x === 'number' && isFinite(x) ? x.toFixed(digits) : '-');

  function update() {
    const shown = matching();
    $('count').textContent = String(shown.length);
    $('count-note').textContent = shown.length > kMaxRows ? ' (the first ' + kMaxRows + ' drawn: narrow the filter)' : '';
    const body = $('episode-rows');
    body.replaceChildren();
    for (const r of shown.slice(0, kMaxRows)) {
      const tr = body.insertRow();
      tr.className = value(r, 'outcome') + (r[col.id] === openEpisode ? ' selected' : '');
      cell(tr, String(r[col.id]));
      cell(tr, String(r[col.session]));
      cell(tr, r[col.task]);
      cell(tr, r[col.method]);
      cell(tr, String(r[col.seed]));
      cell(tr, String(r[col.target]));
      cell(tr, value(r, 'outcome'), 'outcome');
      cell(tr, r[col.reason]);
      cell(tr, r[col.detail], 'detail');
      cell(tr, number(r[col.npe], 4));
      cell(tr, r[col.render] >= 0 ? 'view' : '');
      tr.addEventListener('click', () => { show(r[col.id]); writeHash(); $('viewer').scrollIntoView({block: 'nearest'}); });
    }
  }

  let timer = null;
  function stop() {
    if (timer !== null) clearInterval(timer);
    timer = null;
    $('play').textContent = 'play';
  }

  function show(id) {
    stop();
    const r = rows.find((x) => x[col.id] === id);
    const viewer = $('viewer');
    if (!r) { viewer.hidden = true; openEpisode = -1; return; }
    openEpisode = id;
    for (const tr of $('episode-rows').rows) tr.classList.toggle('selected', Number(tr.cells[0].textContent) === id);
    viewer.hidden = false;
    const v = r[col.render] >= 0 ? data.renders[r[col.render]] : null;
    $('viewer-title').textContent = 'episode ' + id + ': ' + r[col.task] + ' | ' + r[col.method] + ' | target ' +
        r[col.target] + (r[col.seed] !== data.default_seed ? ' | seed ' + r[col.seed] : '') + ' | session ' + r[col.session];
    $('viewer-why').textContent = r[col.success] ? 'success' : 'FAILED: ' + r[col.reason] + (r[col.detail] ? ': ' + r[col.detail] : '');
    $('viewer-why').style.color = r[col.success] ? '#1b7f3b' : '#b00020';
    const media = $('viewer-media');
    $('viewer-none').hidden = v !== null;
    media.hidden = v === null;
    if (!v) return;
    $('viewer-camera').textContent = 'camera ' + v.camera + (v.animated ? '; not executed: the robot follows the plan\'s IK up to where it failed' : '');
    const sheet = $('sheet');
    sheet.hidden = !v.sheet;
    source($('sheet-img'), v.sheet ? v.dir + '/contact_sheet.png' : null);
    const video = $('video');
    video.hidden = !v.mp4;
    source(video, v.mp4 ? v.dir + '/episode.mp4' : null);
    if (v.frames >= 1) video.poster = v.dir + '/frame_0000.png'; else video.removeAttribute('poster');
    const scrub = $('scrubber');
    scrub.hidden = v.frames < 1;
    if (v.frames < 1) source($('scrubber-frame'), null);
    if (v.frames >= 1) {
      const range = $('scrub-range');
      range.max = String(v.frames - 1);
      range.value = '0';
      drawFrame(v);
      range.oninput = () => drawFrame(v);
      $('play').onclick = () => {
        if (timer !== null) { stop(); return; }
        $('play').textContent = 'pause';
        timer = setInterval(() => {
          const k = Number(range.value) + 1;
          if (k >= v.frames) { stop(); return; }
          range.value = String(k);
          drawFrame(v);
        }, 1000 / v.fps);
      };
    }
  }

  // an element of another episode's files keeps none of them
  function source(el, url) {
    if (url) el.src = url; else el.removeAttribute('src');
  }

  function drawFrame(v) {
    const k = Number($('scrub-range').value);
    $('scrubber-frame').src = v.dir + '/frame_' + String(k).padStart(4, '0') + '.png';
    $('scrub-time').textContent = 'frame ' + k + ' of ' + v.frames + ', t = ' + (k / v.fps).toFixed(1) + ' s';
  }

  document.addEventListener('keydown', (e) => {
    const range = $('scrub-range');
    if ($('viewer').hidden || $('scrubber').hidden || e.target.tagName === 'SELECT') return;
    const step = e.key === 'ArrowRight' ? 1 : e.key === 'ArrowLeft' ? -1 : 0;
    if (!step) return;
    range.value = String(Math.min(Number(range.max), Math.max(0, Number(range.value) + step)));
    range.dispatchEvent(new Event('input'));
    e.preventDefault();
  });

  window.addEventListener('hashchange', () => { const id = readHash(); update(); show(id); });
  const first = readHash();
  update();
  show(first);
})();

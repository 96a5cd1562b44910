// Errors: collected for the tests (window.flexarm.errors), shown in a banner for
// people, and the banner goes away once the page has recovered.

const banner = () => document.getElementById('banner');

/** Shows the banner with a message. */
export function showBanner(text) {
  const el = banner();
  el.textContent = text;
  el.hidden = false;
}

/** Hides the banner (the page recovered). */
export function hideBanner() {
  const el = banner();
  if (!el.hidden) el.hidden = true;
}

/** Collects into `errors` every console.error, uncaught error and CSP violation. */
export function collectErrors(errors) {
  const consoleError = console.error.bind(console);
  console.error = (...args) => {
    errors.push(args.map(String).join(' '));
    consoleError(...args);
  };
  const crash = (what) => {
    errors.push(String(what));
    showBanner(`Something went wrong inside flexarm: ${what}. The page starts its computation again; reload it if this stays.`);
  };
  window.addEventListener('error', (e) => crash(e.message));
  window.addEventListener('unhandledrejection', (e) => crash(e.reason && e.reason.message ? e.reason.message : e.reason));
  document.addEventListener('securitypolicyviolation', (e) => {
    errors.push(`blocked by the content security policy: ${e.violatedDirective} ${e.blockedURI}`);
  });
}

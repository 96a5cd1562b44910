// Errors: collected for the tests (window.flexarmErrors), shown in a banner for
// people, and the banner goes away once the page has recovered.

/** Every error the page saw: console.error, uncaught errors, CSP violations. */
export const pageErrors = [];

const banner = () => document.getElementById('banner');

/** Shows the banner with a message. */
export function showBanner(text) {
  const el = banner();
  el.textContent = text;
  el.hidden = false;
}

/** Hides the banner (the page recovered). */
export function hideBanner() {
  banner().hidden = true;
}

/** Installs the collectors; `onCrash` runs after an uncaught error. */
export function installErrorHandlers(onCrash = () => {}) {
  window.flexarmErrors = pageErrors;
  const consoleError = console.error.bind(console);
  console.error = (...args) => {
    pageErrors.push(args.map(String).join(' '));
    consoleError(...args);
  };
  const crash = (what) => {
    pageErrors.push(String(what));
    showBanner(`Something went wrong inside flexarm: ${what}. The page starts its computation again; reload it if this stays.`);
    onCrash(what);
  };
  window.addEventListener('error', (e) => crash(e.message));
  window.addEventListener('unhandledrejection', (e) => crash(e.reason && e.reason.message ? e.reason.message : e.reason));
  document.addEventListener('securitypolicyviolation', (e) => {
    pageErrors.push(`blocked by the content security policy: ${e.violatedDirective} ${e.blockedURI}`);
  });
  return crash;
}

// eslint for the page's modules (www/), run by `cargo xtask test` (both tiers) with
// no warning allowed. Beyond eslint's recommended rules: no module-level mutable
// state (the page's model lives in the controller and changes only in www/state/update.js;
// a factory's closure may hold its own),
// `const` wherever a binding is not reassigned, and `===`.
import js from '@eslint/js';
import globals from 'globals';

const moduleLevelLet = {
  selector: 'Program > VariableDeclaration[kind=/let|var/], Program > ExportNamedDeclaration > VariableDeclaration[kind=/let|var/]',
  message: 'module-level mutable state: keep page state in the model (www/state/update.js), or a closure of a factory',
};

export default [
  { ignores: ['www/pkg/**', 'www/vendor/**', 'dist/**', 'node_modules/**', 'target/**'] },
  js.configs.recommended,
  {
    files: ['www/**/*.js', 'eslint.config.js', 'xtask/*.mjs'],
    languageOptions: {
      ecmaVersion: 2022,
      sourceType: 'module',
      globals: { ...globals.browser, ...globals.worker },
    },
    linterOptions: { reportUnusedDisableDirectives: 'error' },
    rules: {
      'no-restricted-syntax': ['error', moduleLevelLet],
      'prefer-const': 'error',
      eqeqeq: ['error', 'always'],
      'no-var': 'error',
      'no-unused-vars': ['error', { args: 'after-used', caughtErrors: 'none' }],
    },
  },
  {
    files: ['www/tests/**/*.js', 'xtask/*.mjs'],
    languageOptions: { globals: { ...globals.node } },
  },
];

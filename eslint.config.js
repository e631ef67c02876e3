// ESLint: typescript-eslint's recommended rules plus the few habits this project keeps
// (no shadowed names, no unused code). Formatting is Prettier's job (eslint-config-prettier).
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import prettier from 'eslint-config-prettier';
import globals from 'globals';

export default tseslint.config(
  { ignores: ['dist/', 'node_modules/', 'bench-results/', 'coverage/'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  prettier,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      'no-shadow': 'off',
      '@typescript-eslint/no-shadow': 'error',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      eqeqeq: ['error', 'always', { null: 'ignore' }],
      'prefer-const': 'error',
    },
  },
  {
    // src/math is pure TypeScript: it imports only its own files and touches no DOM.
    files: ['src/math/**/*.ts'],
    rules: {
      'no-restricted-imports': ['error', { patterns: [{ regex: '^(?!\\./)', message: 'src/math imports nothing outside itself.' }] }],
      'no-restricted-globals': ['error', 'window', 'document', 'navigator', 'HTMLElement', 'requestAnimationFrame', 'localStorage'],
    },
  },
  {
    // The layers below the deck shell know nothing of it: scenes, exercises and the URL format are used by the deck, not the reverse.
    files: ['src/scenes/**/*.ts', 'src/exercises/**/*.ts', 'src/url/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [{ regex: '(^|/)deck(/|$)', message: 'src/scenes, src/exercises and src/url import nothing from src/deck.' }] },
      ],
    },
  },
  {
    // A scene module's `mount` must be declared as a MountScene, so the compiler checks the contract.
    files: ['src/scenes/*/index.ts'],
    rules: {
      'no-restricted-syntax': [
        'error',
        {
          selector: 'ExportNamedDeclaration > VariableDeclaration > VariableDeclarator[id.name="mount"]:not([id.typeAnnotation])',
          message: 'Declare it as `export const mount: MountScene = defineScene(…)`.',
        },
        {
          selector: 'ExportNamedDeclaration > FunctionDeclaration[id.name="mount"]',
          message: 'A scene is `export const mount: MountScene = defineScene(…)` (src/scenes/README.md).',
        },
      ],
    },
  },
);

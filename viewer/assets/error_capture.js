// strata view: counts what the page reports as an error (console.error, uncaught exceptions,
// rejected promises) on the root element, so that a test reading the DOM sees it. Runs first.
(function () {
  'use strict';
  var errors = [];
  function record(message) {
    errors.push(String(message));
    var root = document.documentElement;
    root.setAttribute('data-console-errors', String(errors.length));
    root.setAttribute('data-console-error-first', errors[0].slice(0, 300));
  }
  var original = console.error;
  console.error = function () {
    record(Array.prototype.map.call(arguments, String).join(' '));
    return original.apply(console, arguments);
  };
  window.addEventListener('error', function (e) { record('uncaught: ' + (e.message || e)); });
  window.addEventListener('unhandledrejection', function (e) { record('unhandled rejection: ' + e.reason); });
  document.documentElement.setAttribute('data-console-errors', '0');
})();
